// bricks/BrickPartition.h: bricks within the budget and inside their disjoint boxes, the
// volume and boundary of the mesh kept, cells conforming inside every brick, the field the
// same at sample points, cells added by clipping counted, no slivers, the same bricks for
// any thread count, and a back-to-front order that every ray through the bricks agrees with.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "bricks/BrickPartition.h"
#include "bricks/PlaneSplit.h"
#include "core/Camera.h"
#include "BrickChecks.h"

namespace ptvr::bricks {
namespace {

Budget cellBudget(std::size_t cells) { return makeBudget({cells, std::nullopt}); }

void expectPartitionOf(const TetMesh& source, const BrickPartition& p, std::size_t maxCells) {
  const PartitionStats& s = p.stats;
  EXPECT_EQ(s.overBudget, 0u);
  EXPECT_EQ(s.slivers, 0u);
  std::size_t cells = 0;
  double volume = 0, boundary = 0;
  // Snapped vertices reach past a brick's box by kSnapRatio of an edge (≤ √3 in the grids).
  const double eps = SplitResult::kSnapRatio * std::sqrt(3.0) + 1e-6 * source.bounds().radius();
  for (const Brick& b : p.bricks) {
    const TetMesh& m = *b.mesh;
    EXPECT_LE(m.cellCount(), maxCells);
    EXPECT_GT(m.cellCount(), 0u);
    cells += m.cellCount();
    volume += test::totalVolume(m);
    EXPECT_EQ(m.quality().nonManifoldFaces, 0u) << m.sourcePath;
    EXPECT_EQ(m.quality().degenerate, 0u) << m.sourcePath;
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
      const glm::dvec3 w = m.worldPosition(std::uint32_t(v));
      for (int a = 0; a < 3; ++a) {
        EXPECT_GE(w[a], b.lo[a] - eps);
        EXPECT_LE(w[a], b.hi[a] + eps);
      }
    }
    // Conformity: every boundary face off the brick's box is a piece of the mesh's boundary.
    boundary += test::boundaryAreaOffBox(m, b.lo, b.hi, eps);
  }
  EXPECT_EQ(cells, s.cells);
  EXPECT_EQ(s.cellsAdded(), cells - source.cellCount());
  const double v = test::totalVolume(source);
  EXPECT_NEAR(volume, v, 1e-5 * v);
  const double inf = 1e300;
  const double sourceBoundary = test::boundaryAreaOffBox(source, glm::dvec3(-inf), glm::dvec3(inf), 0);
  // Off-box area can only be less (parts of the mesh boundary that lie on a brick box).
  EXPECT_LE(boundary, sourceBoundary * (1 + 1e-5));
  // Boxes: disjoint, and together the root box (volume adds up).
  double boxes = 0;
  for (std::size_t i = 0; i < p.bricks.size(); ++i) {
    const glm::dvec3 e = p.bricks[i].hi - p.bricks[i].lo;
    boxes += e.x * e.y * e.z;
    for (std::size_t j = 0; j < i; ++j) {
      const glm::dvec3 lo = glm::max(p.bricks[i].lo, p.bricks[j].lo), hi = glm::min(p.bricks[i].hi, p.bricks[j].hi);
      EXPECT_FALSE(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z) << "bricks " << i << " and " << j << " overlap";
    }
  }
  const glm::dvec3 e = source.bounds().extent();
  EXPECT_NEAR(boxes, e.x * e.y * e.z, 1e-5 * e.x * e.y * e.z);
}

TEST(BrickPartition, AMeshThatFitsIsOneBrickAndNotACopy) {
  auto m = std::make_shared<const TetMesh>(testing::benchGrid(3));
  const BrickPartition p = partitionMesh(m, cellBudget(m->cellCount()));
  ASSERT_EQ(p.bricks.size(), 1u);
  EXPECT_EQ(p.bricks[0].mesh.get(), m.get());
  EXPECT_EQ(p.stats.cellsAdded(), 0u);
  const BrickPartition unlimited = partitionMesh(m, makeBudget({}));
  EXPECT_EQ(unlimited.bricks.size(), 1u);
}

TEST(BrickPartition, AGridSplitsAtItsVertexPlanesWithoutClipping) {
  auto m = std::make_shared<const TetMesh>(testing::benchGrid(8));  // 3072 cells
  const BrickPartition p = partitionMesh(m, cellBudget(400));
  EXPECT_GE(p.bricks.size(), 8u);
  EXPECT_EQ(p.stats.cutCells, 0u);
  EXPECT_EQ(p.stats.cellsAdded(), 0u);
  expectPartitionOf(*m, p, 400);
}

TEST(BrickPartition, ATurnedGridIsClippedExactlyAndKeepsItsField) {
  // 4374 cells. A plane cuts ~3.3·N^(2/3) of a brick's N cells here, each into 4 to 6
  // pieces, so bricks this small grow by half at each split: the budget keeps them above
  // the size where splitting stops paying.
  auto m = std::make_shared<const TetMesh>(test::turnedGrid(9));
  const BrickPartition p = partitionMesh(m, cellBudget(2000));
  EXPECT_GE(p.bricks.size(), 8u);
  EXPECT_GT(p.stats.cutCells, 0u);
  EXPECT_GT(p.stats.cellsAdded(), 0u);
  expectPartitionOf(*m, p, 2000);
  // The field at random points inside the mesh: the same in the brick that holds them.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const Bounds& b = m->bounds();
  int inside = 0;
  for (int i = 0; i < 300; ++i) {
    const glm::dvec3 x = b.lo + glm::dvec3(u(rng), u(rng), u(rng)) * b.extent();
    const auto want = test::fieldAt(*m, x);
    if (!want) continue;
    ++inside;
    for (const Brick& br : p.bricks) {
      if (glm::any(glm::lessThan(x, br.lo)) || glm::any(glm::greaterThan(x, br.hi))) continue;
      const auto got = test::fieldAt(*br.mesh, x, 1e-6);
      ASSERT_TRUE(got) << "point " << i << " is in the box of " << br.mesh->sourcePath << " but in no cell";
      EXPECT_NEAR(*got, *want, 1e-5) << "point " << i;
      break;
    }
  }
  EXPECT_GT(inside, 50);
}

TEST(BrickPartition, TheBricksDoNotDependOnTheThreads) {
  auto m = std::make_shared<const TetMesh>(test::turnedGrid(8));
  const BrickPartition one = partitionMesh(m, cellBudget(1000), {false, 1});
  const BrickPartition two = partitionMesh(m, cellBudget(1000), {false, 2});
  EXPECT_GE(one.bricks.size(), 4u);
  ASSERT_EQ(one.bricks.size(), two.bricks.size());
  for (std::size_t i = 0; i < one.bricks.size(); ++i) {
    EXPECT_EQ(one.bricks[i].mesh->tets, two.bricks[i].mesh->tets);
    EXPECT_EQ(one.bricks[i].mesh->positions, two.bricks[i].mesh->positions);
  }
}

TEST(BrickPartition, AGpuByteBudgetCountsCellsAndVertices) {
  auto m = std::make_shared<const TetMesh>(testing::benchGrid(8));
  const std::size_t bytes = 16 * 1024;
  const BrickPartition p = partitionMesh(m, makeBudget({std::nullopt, std::to_string(bytes)}));
  EXPECT_GT(p.bricks.size(), 1u);
  // --gpu-memory is what stays resident: bricks of at most half of it
  for (const Brick& b : p.bricks)
    EXPECT_LE(GpuFootprint::bytes(b.mesh->cellCount(), b.mesh->vertexCount()), double(bytes) / 2);
  const double whole = GpuFootprint::bytes(m->cellCount(), m->vertexCount());
  const BrickPartition fits = partitionMesh(m, makeBudget({std::nullopt, std::to_string(std::size_t(whole))}));
  EXPECT_EQ(fits.bricks.size(), 1u) << "a mesh that fits the resident bytes is one brick";
}

// The bricks a ray passes through (more than touching), farthest entry first.
std::vector<std::size_t> bricksAlong(const BrickPartition& p, const glm::dvec3& o, const glm::dvec3& d) {
  std::vector<std::pair<double, std::size_t>> hits;
  for (std::size_t i = 0; i < p.bricks.size(); ++i) {
    double t0 = 0, t1 = 1e300;
    for (int a = 0; a < 3; ++a) {
      double lo = (p.bricks[i].lo[a] - o[a]) / d[a], hi = (p.bricks[i].hi[a] - o[a]) / d[a];
      if (lo > hi) std::swap(lo, hi);
      t0 = std::max(t0, lo);
      t1 = std::min(t1, hi);
    }
    if (t1 - t0 > 1e-9) hits.emplace_back(t0, i);
  }
  std::sort(hits.rbegin(), hits.rend());
  std::vector<std::size_t> out;
  for (const auto& h : hits) out.push_back(h.second);
  return out;
}

TEST(BrickPartition, BackToFrontAgreesWithEveryRay) {
  auto m = std::make_shared<const TetMesh>(test::turnedGrid(8));
  const BrickPartition p = partitionMesh(m, cellBudget(800));
  ASSERT_GE(p.bricks.size(), 8u);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const Bounds& b = m->bounds();
  for (int view = 0; view < 40; ++view) {
    Camera cam;
    cam.focalPoint = b.center();
    // Eyes outside and, for some views, inside the mesh.
    const double r = (view % 4 == 0 ? 0.3 : 3.0) * b.radius();
    cam.position = b.center() + r * glm::dvec3(u(rng), u(rng), u(rng));
    cam.parallel = view % 3 == 0;
    const std::vector<std::size_t> order = p.backToFront(cam);
    ASSERT_EQ(order.size(), p.bricks.size());
    std::vector<std::size_t> rank(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = k;
    const glm::dvec3 dir = glm::normalize(cam.focalPoint - cam.position);
    for (int ray = 0; ray < 200; ++ray) {
      const glm::dvec3 target = b.center() + 0.5 * b.extent() * glm::dvec3(u(rng), u(rng), u(rng));
      // Parallel: rays along the view direction from a far plane; perspective: from the eye.
      const glm::dvec3 d = cam.parallel ? dir : glm::normalize(target - cam.position);
      const glm::dvec3 o = cam.parallel ? target - 10 * b.radius() * dir : cam.position;
      const auto along = bricksAlong(p, o, d);
      for (std::size_t k = 1; k < along.size(); ++k)
        EXPECT_LT(rank[along[k - 1]], rank[along[k]]) << "view " << view << ", ray " << ray;
    }
  }
}

}  // namespace
}  // namespace ptvr::bricks
