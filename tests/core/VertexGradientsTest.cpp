// Per-vertex gradients: exact for linear fields (on every vertex, whatever the cells'
// shapes), degenerate cells ignored, the cache follows the array's revision.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "core/Error.h"
#include "core/TetMesh.h"
#include "core/VertexGradients.h"

using namespace ptvr;

namespace {

// Two tets sharing a face, plus a sliver hanging off vertex 1, far from the origin.
TetMesh twoTetsAndSliver(double (*field)(glm::dvec3)) {
  TetMesh m;
  const std::vector<glm::dvec3> world = {{1e7, 0, 0},     {1e7 + 1, 0, 0}, {1e7, 1, 0},
                                         {1e7, 0, 1},     {1e7 + 1, 1, 1}, {1e7 + 2, 0, 0},
                                         {1e7 + 1.5, 0, 1e-4}};
  m.setWorldPositions(world);
  m.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}, {1, 5, 4, 6}};
  PointArray a{"f", {}};
  for (const auto& p : world) a.values.push_back(float(field(p - glm::dvec3(1e7, 0, 0))));
  m.arrays.push_back(a);
  return m;
}

double linear(glm::dvec3 p) { return 2 * p.x - 3 * p.y + 0.5 * p.z + 1; }

}  // namespace

TEST(VertexGradients, ExactForLinearField) {
  const TetMesh m = twoTetsAndSliver(linear);
  const auto g = computeVertexGradients(m, m.arrays[0].values);
  ASSERT_EQ(g.size(), m.vertexCount());
  for (std::size_t v = 0; v < g.size(); ++v) {
    // vertices 5 and 6 lie only in the sliver, whose gradient carries the float scalars'
    // rounding divided by its 1e-4 height; the others are dominated by the good cells
    const double tol = v >= 5 ? 2e-2 : 1e-4;
    EXPECT_NEAR(g[v].x, 2.0, tol) << "vertex " << v;
    EXPECT_NEAR(g[v].y, -3.0, tol) << "vertex " << v;
    EXPECT_NEAR(g[v].z, 0.5, tol) << "vertex " << v;
  }
  const glm::dvec3 c = cellGradient(m, m.arrays[0].values, 1);
  EXPECT_NEAR(glm::length(c - glm::dvec3(2, -3, 0.5)), 0.0, 1e-5);
}

TEST(VertexGradients, VolumeWeightedAverage) {
  // a field that is linear per cell with different gradients: vertex 1, 2, 3 average the
  // two cells by volume (1/6 each here, since both cells have volume 1/6)
  TetMesh m;
  m.setWorldPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}});
  m.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  m.arrays.push_back({"f", {0, 1, 0, 0, 5}});
  const auto g0 = cellGradient(m, m.arrays[0].values, 0);
  const auto g1 = cellGradient(m, m.arrays[0].values, 1);
  const double v0 = std::abs(m.signedVolumes()[0]), v1 = std::abs(m.signedVolumes()[1]);
  const auto g = computeVertexGradients(m, m.arrays[0].values);
  const glm::dvec3 expected = (v0 * g0 + v1 * g1) / (v0 + v1);
  EXPECT_NEAR(glm::length(glm::dvec3(g[1]) - expected), 0.0, 1e-6);
  EXPECT_NEAR(glm::length(glm::dvec3(g[0]) - g0), 0.0, 1e-6);
  EXPECT_NEAR(glm::length(glm::dvec3(g[4]) - g1), 0.0, 1e-6);
}

TEST(VertexGradients, DegenerateCellsContributeNothing) {
  TetMesh m;
  m.setWorldPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 2, 0}});
  // cell 1 is flat (all in z = 0), cell 2 repeats a vertex
  m.tets = {{0, 1, 2, 3}, {0, 1, 2, 4}, {0, 0, 1, 4}};
  m.arrays.push_back({"f", {0, 1, 2, 3, 1e6}});
  const auto g = computeVertexGradients(m, m.arrays[0].values);
  EXPECT_NEAR(g[0].x, 1.0, 1e-6);
  EXPECT_NEAR(g[0].y, 2.0, 1e-6);
  EXPECT_NEAR(g[0].z, 3.0, 1e-6);
  EXPECT_EQ(g[4], glm::vec3(0.f));  // only in degenerate cells
  EXPECT_EQ(cellGradient(m, m.arrays[0].values, 1), glm::dvec3(0.0));
}

TEST(VertexGradients, CacheFollowsRevision) {
  TetMesh m = twoTetsAndSliver(linear);
  const auto& g = m.vertexGradients(0);
  EXPECT_NEAR(g[0].x, 2.0, 1e-4);
  for (auto& v : m.arrays[0].values) v = -v;
  ++m.arrays[0].revision;
  EXPECT_NEAR(m.vertexGradients(0)[0].x, -2.0, 1e-4);
  EXPECT_THROW(m.vertexGradients(3), Error);
  EXPECT_THROW(computeVertexGradients(m, std::vector<float>(2)), Error);
}
