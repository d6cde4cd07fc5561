// mpi/RankRegions.h: the ranks' subtrees hold every brick once, balanced as the tree
// allows; in any view a rank's bricks are consecutive in the bricks' front-to-back order
// (so one image per rank composites exactly), rankOrder follows that order, and a rank's
// sub-partition orders its bricks as the whole partition does.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>

#include <glm/common.hpp>

#include "bricks/BrickPartition.h"
#include "core/Camera.h"
#include "mpi/RankRegions.h"
#include "sort/testing/SyntheticMeshes.h"

namespace ptvr::mpi {
namespace {

bricks::BrickPartition gridPartition(std::size_t brickCells) {
  auto mesh = std::make_shared<const TetMesh>(testing::benchGrid(10));
  return bricks::partitionMesh(mesh, bricks::makeBudget({brickCells, std::nullopt}));
}

std::vector<Camera> cameras(const Bounds& b) {
  std::vector<Camera> out;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 12; ++i) {
    Camera c = Camera::reset(b, 1.0);
    c.azimuth(180 * u(rng));
    c.elevation(80 * u(rng));
    c.parallel = i % 3 == 0;
    if (i % 4 == 1) c.position = b.center() + 0.2 * b.radius() * glm::dvec3(u(rng), u(rng), u(rng));  // inside
    out.push_back(c);
  }
  return out;
}

TEST(RankRegions, EveryBrickOnceAndTheRanksBalanced) {
  const bricks::BrickPartition p = gridPartition(200);
  ASSERT_GE(p.bricks.size(), 16u);
  for (int ranks : {1, 2, 3, 4, 5, 8}) {
    const RankRegions r = assignRanks(p, ranks);
    std::vector<int> owner(p.bricks.size(), -1);
    std::size_t cells = 0, most = 0;
    for (int rank = 0; rank < ranks; ++rank) {
      ASSERT_GE(r.root[std::size_t(rank)], 0) << ranks << " ranks: rank " << rank << " has nothing";
      for (std::size_t b : r.bricks[std::size_t(rank)]) {
        EXPECT_EQ(owner[b], -1) << "brick " << b << " twice";
        owner[b] = rank;
      }
      cells += r.cells[std::size_t(rank)];
      most = std::max(most, r.cells[std::size_t(rank)]);
    }
    EXPECT_EQ(std::count(owner.begin(), owner.end(), -1), 0) << ranks << " ranks: a brick no rank draws";
    EXPECT_EQ(cells, p.stats.cells);
    // The largest share: at most twice the mean (splits halve the biggest subtree first).
    EXPECT_LE(double(most), 2.0 * double(cells) / ranks + 1) << ranks << " ranks";
  }
}

TEST(RankRegions, MoreRanksThanBricksLeavesSomeEmpty) {
  const bricks::BrickPartition p = gridPartition(3000);
  const RankRegions r = assignRanks(p, int(p.bricks.size()) + 2);
  EXPECT_EQ(std::count(r.root.begin(), r.root.end(), -1), 2);
}

TEST(RankRegions, ARanksBricksAreConsecutiveInEveryView) {
  const bricks::BrickPartition p = gridPartition(200);
  for (int ranks : {2, 3, 4, 8}) {
    const RankRegions r = assignRanks(p, ranks);
    std::vector<int> owner(p.bricks.size());
    for (int rank = 0; rank < ranks; ++rank)
      for (std::size_t b : r.bricks[std::size_t(rank)]) owner[b] = rank;
    Bounds box{p.bricks[0].lo, p.bricks[0].hi};
    for (const bricks::Brick& b : p.bricks) {
      box.lo = glm::min(box.lo, b.lo);
      box.hi = glm::max(box.hi, b.hi);
    }
    for (const Camera& c : cameras(box)) {
      std::vector<std::size_t> order = p.backToFront(c);
      std::reverse(order.begin(), order.end());
      std::vector<int> runs;
      for (std::size_t b : order)
        if (runs.empty() || runs.back() != owner[b]) runs.push_back(owner[b]);
      EXPECT_EQ(runs.size(), std::size_t(ranks)) << "a rank's bricks are split in a view's order";
      EXPECT_EQ(rankOrder(p, r, c), runs);
      // Each rank's own partition orders its bricks as the whole one does.
      for (int rank = 0; rank < ranks; ++rank) {
        const auto sub = subPartition(p, r, rank);
        std::vector<std::size_t> want;
        for (std::size_t b : p.backToFront(c))
          if (owner[b] == rank) want.push_back(b);
        std::vector<std::size_t> got;
        for (std::size_t local : sub->backToFront(c)) got.push_back(r.bricks[std::size_t(rank)][local]);
        EXPECT_EQ(got, want) << "rank " << rank;
        for (std::size_t local = 0; local < sub->bricks.size(); ++local)
          EXPECT_EQ(sub->bricks[local].mesh, p.bricks[r.bricks[std::size_t(rank)][local]].mesh);
      }
    }
  }
}

}  // namespace
}  // namespace ptvr::mpi
