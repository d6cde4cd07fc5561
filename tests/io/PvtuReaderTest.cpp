// io/PvtuReader.h: a .pvtu's pieces (tests/io/data/pvtu: meshes/post.vtk in 3 pieces by
// tools/make-pvtu-fixture.py) join into the mesh they were cut from: the same cells, the
// same boundary (the pieces' copies of their shared points welded, so no face between
// pieces is left as boundary); a missing or truncated piece is an Error naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/Error.h"
#include "io/MeshReader.h"
#include "../common/Scratch.h"

namespace ptvr {
namespace {

namespace fs = std::filesystem;
const std::string kData = std::string(PTVR_SOURCE_DIR) + "/tests/io/data/pvtu";

std::string errorOf(const std::string& path) {
  try {
    readMesh(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(PvtuReader, PiecesJoinIntoTheMeshTheyWereCutFrom) {
  const TetMesh whole = readMesh(std::string(PTVR_SOURCE_DIR) + "/meshes/post.vtk");
  const TetMesh joined = readMesh(kData + "/post.pvtu");
  EXPECT_EQ(joined.cellCount(), whole.cellCount());
  // post.vtk's own 88 coincident vertices (a seam) have equal values, so they weld too.
  EXPECT_EQ(joined.vertexCount(), whole.vertexCount() - 88);
  EXPECT_EQ(joined.boundaryFaces().size(), whole.boundaryFaces().size()) << "a face between pieces is left open";
  EXPECT_EQ(joined.quality().nonManifoldFaces, 0u);
  EXPECT_EQ(joined.range(0).lo, whole.range(0).lo);
  EXPECT_EQ(joined.range(0).hi, whole.range(0).hi);
  bool noted = false;
  for (const auto& n : joined.readerNotes) noted |= n.rfind("pieces: 3 joined; ", 0) == 0;
  EXPECT_TRUE(noted);
}

TEST(PvtuReader, AMissingOrTruncatedPieceIsNamed) {
  const fs::path dir = test::scratchDirFor("io");
  for (const auto& e : fs::directory_iterator(kData)) fs::copy_file(e.path(), dir / e.path().filename());
  fs::resize_file(dir / "post_1.vtu", 20000);
  const std::string truncated = errorOf((dir / "post.pvtu").string());
  EXPECT_NE(truncated.find("readPvtu: " + (dir / "post.pvtu").string() + ": piece 1 cannot be read: readVtu: " +
                           (dir / "post_1.vtu").string()),
            std::string::npos)
      << truncated;
  fs::remove(dir / "post_2.vtu");
  EXPECT_EQ(errorOf((dir / "post.pvtu").string()),
            "readPvtu: " + (dir / "post.pvtu").string() + ": piece 2, " + (dir / "post_2.vtu").string() + ", is missing");
  test::writeFile(dir / "none.pvtu", "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\"></VTKFile>\n");
  EXPECT_NE(errorOf((dir / "none.pvtu").string()).find("names no <Piece Source=...> file"), std::string::npos);
}

}  // namespace
}  // namespace ptvr
