// ReadOptions::firstArrayOnly: arrays[0] is bit for bit that of a full read (every
// format), and the arrays nobody asked for are not read from the file where the format
// allows it (a .vtu whose second array is garbage reads; a full read of it fails).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include <gtest/gtest.h>

#include "core/Error.h"
#include "io/MeshReader.h"
#include "io/MeshWriter.h"
#include "TestFiles.h"
#include "../common/StatsChecks.h"

namespace ptvr {
namespace {

using test::allNotes;
using test::hasNote;

using test::scratchDir;
using test::writeFile;
using test::expectOnlyArray;
using test::readFirstArrayOnly;


// Reads `path` twice, with every array and with firstArrayOnly; arrays[0] must agree
// in name and in every bit, as must the mesh it lives on. Returns the first-only mesh.
TetMesh expectSameFirstArray(const std::string& path, ReadOptions options = {}) {
  options.arrays.clear();
  options.firstArrayOnly = false;
  const TetMesh full = readMesh(path, options);
  options.firstArrayOnly = true;
  TetMesh first = readMesh(path, options);
  EXPECT_EQ(first.vertexCount(), full.vertexCount()) << path;
  EXPECT_EQ(first.cellCount(), full.cellCount()) << path;
  EXPECT_EQ(first.arrays.empty(), full.arrays.empty()) << path;
  if (full.arrays.empty() || first.arrays.empty()) return first;
  EXPECT_EQ(first.arrays[0].name, full.arrays[0].name) << path;
  const auto& a = first.arrays[0].values;
  const auto& b = full.arrays[0].values;
  EXPECT_EQ(a.size(), b.size()) << path;
  if (a.size() == b.size()) {
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0)
        << path << ": array '" << full.arrays[0].name << "' differs from a full read's";
  }
  // What is kept beyond arrays[0] can only be the components of a vector arrays[0].
  for (std::size_t i = 1; i < first.arrays.size(); ++i)
    EXPECT_EQ(first.arrays[i].name.rfind(first.arrays[0].name + "_", 0), 0u)
        << path << ": kept '" << first.arrays[i].name << "'";
  EXPECT_LE(first.arrays.size(), full.arrays.size()) << path;
  if (first.arrays.size() < full.arrays.size()) {
    EXPECT_TRUE(hasNote(first, "point arrays loaded: 1 of ")) << path << allNotes(first);
  }
  return first;
}

// --- every format, real meshes -------------------------------------------------------

TEST(FirstArrayTest, BundledLegacyVtk) {
  expectSameFirstArray(std::string(PTVR_SOURCE_DIR) + "/meshes/post.vtk");
}

TEST(FirstArrayTest, SharedLegacyVtk) {
  PTVR_REQUIRE_SHARED(path, "vtkdata-post-tets/post.vtk");
  expectSameFirstArray(path);
}

TEST(FirstArrayTest, AsciiInp) {
  PTVR_REQUIRE_SHARED(path, "spx/spx.inp");
  expectSameFirstArray(path);
}

TEST(FirstArrayTest, ExodusReadsOnlyTheFirstNodeVariable) {
  PTVR_REQUIRE_SHARED(path, "disk_out_ref/disk_out_ref.ex2");
  const TetMesh m = expectSameFirstArray(path);
  ASSERT_EQ(m.arrays.size(), 1u);
  EXPECT_EQ(m.arrays[0].name, "Temp");
  EXPECT_TRUE(hasNote(m, "point arrays loaded: 1 of 7 ('Temp', the first; --array picks another)"))
      << allNotes(m);
}

TEST(FirstArrayTest, Plot3dWithoutPressure) {
  PTVR_REQUIRE_SHARED(path, "oxygen-post/postxyz.bin");
  ReadOptions o;
  o.qFile = test::sharedMesh("oxygen-post/postq.bin");
  const TetMesh m = expectSameFirstArray(path, o);
  ASSERT_EQ(m.arrays.size(), 1u);
  EXPECT_EQ(m.arrays[0].name, "Density");
  EXPECT_TRUE(hasNote(m, "1 of 4 ('Density'")) << allNotes(m);
  EXPECT_TRUE(hasNote(m, "reads the whole q file")) << allNotes(m);
}

TEST(FirstArrayTest, Plot3dBluntFin) {
  PTVR_REQUIRE_SHARED(path, "bluntfin/bluntfinxyz.bin");
  ReadOptions o;
  o.qFile = test::sharedMesh("bluntfin/bluntfinq.bin");
  expectSameFirstArray(path, o);
}

TEST(FirstArrayTest, VtuWrittenFromExodus) {
  PTVR_REQUIRE_SHARED(src, "disk_out_ref/disk_out_ref.ex2");
  const std::string path = (scratchDir() / "disk.vtu").string();
  writeVtu(readMesh(src), path);
  const TetMesh m = expectSameFirstArray(path);
  ASSERT_EQ(m.arrays.size(), 1u);
  EXPECT_TRUE(hasNote(m, "point arrays loaded: 1 of 10 ('Temp'")) << allNotes(m);
}

TEST(FirstArrayTest, Off) {
  const std::string path = writeFile(scratchDir() / "one.off",
                                     "4 1\n0 0 0 0.5\n1 0 0 1\n0 1 0 2\n0 0 1 3\n0 1 2 3\n");
  const TetMesh m = expectSameFirstArray(path);
  EXPECT_EQ(m.arrays.size(), 1u);
}

// --- generated files: vectors, order, bookkeeping -------------------------------------

const char* kTetPoints = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";

// Legacy: a vector before a scalar, as FIELD-free attributes. arrays[0] is the vector's
// magnitude; its components may stay.
TEST(FirstArrayTest, LegacyVectorFirst) {
  std::ostringstream os;
  os << "# vtk DataFile Version 3.0\nv\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
     << kTetPoints << "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\nPOINT_DATA 4\n"
     << "VECTORS vel float\n1 2 3\n0.1 0.2 0.3\n-1 0 0\n3 4 0\n"
     << "SCALARS s float 1\nLOOKUP_TABLE default\n1 2 3 4\n";
  const TetMesh m = expectSameFirstArray(writeFile(scratchDir() / "vec.vtk", os.str()));
  ASSERT_FALSE(m.arrays.empty());
  EXPECT_EQ(m.arrays[0].name, "vel");
  EXPECT_TRUE(hasNote(m, "parses every array")) << allNotes(m);
}

// ASCII .inp with a vector first and a scalar after.
TEST(FirstArrayTest, InpVectorFirst) {
  const std::string text =
      "4 1 4 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n"
      "2 3 1\nvel, m/s\np, Pa\n1 1 2 3 7\n2 0.5 0 0 8\n3 0 0 2 9\n4 3 4 0 10\n";
  const TetMesh m = expectSameFirstArray(writeFile(scratchDir() / "vec.inp", text));
  ASSERT_EQ(m.arrays.size(), 4u);  // vel, vel_X, vel_Y, vel_Z
  EXPECT_EQ(m.arrays[0].name, "vel");
  EXPECT_TRUE(hasNote(m, "point arrays loaded: 1 of 2 ('vel'")) << allNotes(m);
}

// The second column of an ASCII .inp is never parsed: a word there is no error.
TEST(FirstArrayTest, InpSecondColumnIsNotParsed) {
  const std::string text =
      "4 1 2 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 4\n"
      "2 1 1\ngood, x\nbad, y\n1 1 oops\n2 2 oops\n3 3 oops\n4 4 oops\n";
  const std::string path = writeFile(scratchDir() / "bad.inp", text);
  EXPECT_ERROR_WITH(readMesh(path), "bad.inp", "oops");
  expectOnlyArray(readFirstArrayOnly(path), "good", {1, 2, 3, 4});
}

// An inline ASCII .vtu of one tetrahedron with the given PointData body.
std::string tetVtu(const std::string& pointData) {
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     << "<UnstructuredGrid><Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n"
     << "<PointData>\n" << pointData << "</PointData>\n"
     << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n"
     << kTetPoints << "</DataArray></Points>\n"
     << "<Cells>\n"
     << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3</DataArray>\n"
     << "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">4</DataArray>\n"
     << "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10</DataArray>\n"
     << "</Cells>\n</Piece></UnstructuredGrid></VTKFile>\n";
  return os.str();
}

std::string dataArray(const std::string& name, const std::string& body, int components = 1) {
  return "<DataArray type=\"Float32\" Name=\"" + name + "\" NumberOfComponents=\"" +
         std::to_string(components) + "\" format=\"ascii\">" + body + "</DataArray>\n";
}

// The proof that the unasked array is not read: its contents are garbage and too short.
// A full read fails on it; firstArrayOnly never decodes it.
TEST(FirstArrayTest, VtuGarbageSecondArrayIsNotRead) {
  const std::string path = writeFile(scratchDir() / "garbage.vtu",
      tetVtu(dataArray("good", "0.5 1.5 2.5 3.5") + dataArray("bad", "1 2 garbage")));
  EXPECT_ERROR_WITH(readMesh(path), "garbage.vtu", "Cannot read point data array \"bad\"");
  const TetMesh m = readFirstArrayOnly(path);
  expectOnlyArray(m, "good", {0.5f, 1.5f, 2.5f, 3.5f});
  EXPECT_TRUE(hasNote(m, "point arrays loaded: 1 of 2 ('good', the first; --array picks another)"))
      << allNotes(m);
  // Asking for it by name reads it, and fails as the full read does.
  ReadOptions o;
  o.arrays = {"bad"};
  EXPECT_ERROR_WITH(readMesh(path, o), "garbage.vtu");
}

// A bookkeeping array first (vtkOriginalPointIds) is passed over, as a full read does.
TEST(FirstArrayTest, VtuBookkeepingFirstIsSkipped) {
  const std::string path = writeFile(scratchDir() / "bookkeeping.vtu",
      tetVtu(dataArray("vtkOriginalPointIds", "0 1 2 3") + dataArray("vel", "1 0 0 0 2 0 0 0 3 1 1 1", 3) +
             dataArray("bad", "garbage")));
  const TetMesh m = readFirstArrayOnly(path);
  ASSERT_EQ(m.arrays.size(), 4u);  // vel, vel_X, vel_Y, vel_Z
  EXPECT_EQ(m.arrays[0].name, "vel");
  EXPECT_FLOAT_EQ(m.arrays[0].values[3], std::sqrt(3.0f));
}

// A string array first yields nothing numeric: every array is read and the first
// numeric one taken, as a full read takes it.
TEST(FirstArrayTest, VtuStringFirstFallsBackToAll) {
  const std::string path = writeFile(scratchDir() / "string_first.vtu",
      tetVtu("<DataArray type=\"String\" Name=\"label\" format=\"ascii\">97 0 98 0 99 0 100 0</DataArray>\n" +
             dataArray("p", "4 3 2 1") + dataArray("q", "1 1 1 1")));
  const TetMesh m = expectSameFirstArray(path);
  ASSERT_EQ(m.arrays.size(), 1u);
  EXPECT_EQ(m.arrays[0].name, "p");
  EXPECT_TRUE(hasNote(m, "is not numeric: every array was read")) << allNotes(m);
}

// With --array the named one is read, firstArrayOnly or not.
TEST(FirstArrayTest, NamedArrayWins) {
  const std::string path = writeFile(scratchDir() / "two.vtu",
      tetVtu(dataArray("a", "1 2 3 4") + dataArray("b", "5 6 7 8")));
  ReadOptions o;
  o.firstArrayOnly = true;
  o.arrays = {"b"};
  const TetMesh m = readMesh(path, o);
  ASSERT_EQ(m.arrays.size(), 1u);
  EXPECT_EQ(m.arrays[0].name, "b");
  EXPECT_FALSE(hasNote(m, "point arrays loaded")) << allNotes(m);
}

}  // namespace
}  // namespace ptvr
