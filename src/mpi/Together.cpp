#include "mpi/Together.h"

#include <algorithm>

namespace ptvr::mpi {

bricks::BudgetOptions defaultBudget(std::size_t cells, int ranks) {
  bricks::BudgetOptions b;
  b.brickCells = std::max<std::size_t>(1, (cells + 4 * std::size_t(ranks) - 1) / (4 * std::size_t(ranks)));
  return b;
}

void requireSamePartition(const MpiSession& mpi, const bricks::BrickPartition& whole) {
  std::string tree;
  for (const bricks::KdNode& n : whole.nodes)
    tree += std::to_string(n.axis) + ":" + std::string(reinterpret_cast<const char*>(&n.split), sizeof n.split) + ":" +
            std::to_string(n.brick) + ";";
  for (const bricks::Brick& b : whole.bricks) tree += std::to_string(b.cells) + ",";
  mpi.requireSame("brick partition", tree);
}

}  // namespace ptvr::mpi
