// io/CellSplit and io/MeshAssembly without a file: VTK-style cells (meshFromCells, the
// way in of our own AVS UCD reader) are checked, split conforming and joined with their
// notes as every VTK-based reader's are.
#include "io/MeshAssembly.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/Error.h"
#include "TestFiles.h"
#include "../common/StatsChecks.h"

namespace ptvr {
namespace {

using test::errorOf;
using test::hasNote;

constexpr int kTetra = 10, kHexahedron = 12, kTriangle = 5;  // VTK cell type ids

// Two unit cubes side by side along x, as hexahedra in VTK vertex order, and a point
// array "s" = x.
io::CellSoup twoCubes() {
  io::CellSoup c;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) c.points.push_back({double(i), double(j), double(k)});
  auto id = [](int i, int j, int k) { return std::int64_t(i + 3 * (j + 2 * k)); };
  for (int i = 0; i < 2; ++i) {
    c.types.push_back(kHexahedron);
    for (auto v : {id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 1, 0), id(i, 1, 0), id(i, 0, 1), id(i + 1, 0, 1),
                   id(i + 1, 1, 1), id(i, 1, 1)})
      c.connectivity.push_back(v);
    c.offsets.push_back(std::int64_t(c.connectivity.size()));
  }
  PointArray s{"s", {}};
  for (const auto& p : c.points) s.values.push_back(float(p.x));
  c.arrays.push_back(s);
  return c;
}

TEST(MeshAssembly, HexahedraSplitConformingWithTheirNotes) {
  const TetMesh m = io::meshFromCells(twoCubes(), "cubes.test", "test cells", {});
  EXPECT_EQ(m.vertexCount(), 12u);
  double volume = 0;
  for (double v : m.signedVolumes()) volume += std::abs(v);
  EXPECT_NEAR(volume, 2.0, 1e-12);
  // Conforming: the 10 boundary quads become 20 triangles; the shared quad is matched.
  EXPECT_EQ(m.boundaryFaces().size(), 20u);
  EXPECT_EQ(m.quality().nonManifoldFaces, 0u);
  EXPECT_TRUE(hasNote(m, "format: test cells"));
  EXPECT_TRUE(hasNote(m, "cells in file: 2 hexahedra"));
  EXPECT_TRUE(hasNote(m, "2 hexahedra split into " + std::to_string(m.cellCount()) +
                             " tetrahedra (VTK ordered triangulator)"));
  ASSERT_EQ(m.arrays.size(), 1u);
  EXPECT_EQ(m.arrays[0].name, "s");
}

TEST(MeshAssembly, RequestedArraysMustExist) {
  ReadOptions o;
  o.arrays = {"nope"};
  EXPECT_EQ(errorOf([&] { io::meshFromCells(twoCubes(), "cubes.test", "test cells", o); }),
            "readMesh: cubes.test: no point array 'nope'; the file has: s");
}

TEST(MeshAssembly, CellsThatAreNoVolumesAndBadIndicesAreRefused) {
  io::CellSoup c = twoCubes();
  c.types.push_back(kTriangle);
  for (std::int64_t v : {0, 1, 3}) c.connectivity.push_back(v);
  c.offsets.push_back(std::int64_t(c.connectivity.size()));
  EXPECT_EQ(errorOf([&] { io::meshFromCells(c, "tri.test", "test cells", {}); }),
            "readMesh: tri.test: ptvr renders tetrahedra (and splits hexahedra, voxels, wedges and pyramids), "
            "but the file has 1 triangle (first: cell 2)");
  io::CellSoup t;
  t.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  t.types = {kTetra};
  t.connectivity = {0, 1, 2, 7};
  t.offsets = {0, 4};
  EXPECT_EQ(errorOf([&] { io::meshFromCells(t, "tet.test", "test cells", {}); }),
            "readMesh: tet.test: cell 0 has vertex 7, but the mesh has 4 vertices");
}

}  // namespace
}  // namespace ptvr
