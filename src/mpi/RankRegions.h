#pragma once
// Which bricks each MPI rank draws (issue #19): the k-d tree cut into as many subtrees as
// there are ranks, by splitting the subtree with the most cells until there are enough
// (a leaf cannot be split: with fewer bricks than ranks, some ranks draw nothing). A
// subtree's bricks fill one convex box, so in every view they are consecutive in the
// bricks' visibility order, and one image per rank composites exactly in the order of
// the ranks' boxes (rankOrder), which IceT's ordered compositing needs. MPI-free.
#include <cstddef>
#include <vector>

#include "bricks/BrickPartition.h"
#include "core/Camera.h"

namespace ptvr::mpi {

struct RankRegions {
  std::vector<int> root;                          // per rank: its subtree's node, -1: none
  std::vector<std::vector<std::size_t>> bricks;   // per rank: its bricks (partition indices)
  std::vector<std::size_t> cells;                 // per rank
};

RankRegions assignRanks(const bricks::BrickPartition& partition, int ranks);

// The ranks front to back for `camera` (ranks without bricks last).
std::vector<int> rankOrder(const bricks::BrickPartition& partition, const RankRegions& regions,
                           const Camera& camera);

// The partition of one rank's subtree: its nodes renumbered from its root, its bricks (the
// meshes they hold, or the partition's store read through the rank's numbering), the same
// origin; stats are the whole partition's.
std::shared_ptr<const bricks::BrickPartition> subPartition(const bricks::BrickPartition& partition,
                                                           const RankRegions& regions, int rank);

// The partition's k-d tree and boxes without the bricks' meshes (nor its store): what
// rankOrder and requireSamePartition need, kept once a rank has its own share, so that the
// other ranks' bricks are not held.
std::shared_ptr<const bricks::BrickPartition> treeOf(const bricks::BrickPartition& partition);

}  // namespace ptvr::mpi
