// io/VtuAppendedData: the .vtu scalar fast path of a series reads what writeVtu wrote, bit
// for bit as readMesh does, and says nullopt rather than guess on anything else.
#include "io/VtuAppendedData.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/MeshReader.h"
#include "io/MeshWriter.h"
#include "TestFiles.h"

namespace ptvr {
namespace {

// Two tetrahedra sharing a face, with arrays "a" and "b" offset by `shift`.
TetMesh twoTets(float shift, double z = 1.0) {
  TetMesh m;
  m.setWorldPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, z}, {1, 1, z}});
  m.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  m.arrays.push_back({"a", {0.5f + shift, 1, 2, 3, 4.25f}});
  m.arrays.push_back({"b", {-1, -2, -3, -4, -5 - shift}});
  return m;
}

std::string written(const TetMesh& m, const std::string& name) {
  const std::string path = (test::scratchDir() / name).string();
  writeVtu(m, path);
  return path;
}

const io::VtuBlock* block(const io::VtuLayout& layout, const std::string& section, const std::string& name) {
  for (const auto& b : layout.blocks)
    if (b.section == section && b.name == name) return &b;
  return nullptr;
}

TEST(VtuAppendedData, DecodesWhatReadMeshReads) {
  const std::string path = written(twoTets(0.125f), "two.vtu");
  const auto bytes = io::readFileBytes(path);
  ASSERT_TRUE(bytes);
  const auto layout = io::parseVtuLayout(*bytes);
  ASSERT_TRUE(layout);
  EXPECT_EQ(layout->points, 5u);
  EXPECT_EQ(layout->cells, 2u);
  const TetMesh read = readMesh(path);
  for (const auto& array : read.arrays) {
    const io::VtuBlock* b = block(*layout, "PointData", array.name);
    ASSERT_TRUE(b) << array.name;
    const auto values = io::decodeScalars(*layout, *b, *bytes);
    ASSERT_TRUE(values) << array.name;
    EXPECT_EQ(*values, array.values) << array.name;
  }
}

TEST(VtuAppendedData, StoredTopologyTellsMeshesApart) {
  auto topology = [](const std::string& path) {
    const auto bytes = io::readFileBytes(path);
    const auto layout = io::parseVtuLayout(*bytes);
    return layout ? io::storedTopology(*layout, *bytes) : std::string();
  };
  const std::string a = topology(written(twoTets(0), "a.vtu"));
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(topology(written(twoTets(7), "b.vtu")), a);            // other scalars, same mesh
  EXPECT_NE(topology(written(twoTets(0, 2.0), "c.vtu")), a);       // a moved vertex
}

TEST(VtuAppendedData, AnythingElseIsNullopt) {
  EXPECT_FALSE(io::readFileBytes((test::scratchDir() / "missing.vtu").string()));
  EXPECT_FALSE(io::parseVtuLayout("<VTKFile type=\"UnstructuredGrid\"><Piece/></VTKFile>"));  // no appended data
  const auto bytes = io::readFileBytes(written(twoTets(0), "cut.vtu"));
  ASSERT_TRUE(bytes);
  // Cut inside the appended data: a block no longer fits in the file.
  const std::string cut = bytes->substr(0, bytes->find("_", bytes->find("<AppendedData")) + 20);
  EXPECT_FALSE(io::parseVtuLayout(cut));
  // Big-endian data is not decoded here.
  std::string big = *bytes;
  big.replace(big.find("LittleEndian"), 12, "BigEndian");
  EXPECT_FALSE(io::parseVtuLayout(big));
}

}  // namespace
}  // namespace ptvr
