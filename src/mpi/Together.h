#pragma once
// What every distributed step shares (mpi/DistributedRender, mpi/RankRenderer): a step
// whose errors every rank learns, the default budget, and the check that every rank cut
// the same bricks.
#include <cstddef>
#include <exception>
#include <new>
#include <string>

#include "bricks/BrickBudget.h"
#include "bricks/BrickPartition.h"
#include "core/Error.h"
#include "core/OutOfMemory.h"
#include "mpi/MpiSession.h"

namespace ptvr::mpi {

// Runs `step` on every rank; when it throws on any, every rank throws the first error.
template <class F>
void together(const MpiSession& mpi, F&& step) {
  std::string error;
  try {
    step();
  } catch (const std::bad_alloc&) {
    error = outOfMemoryMessage();
  } catch (const std::exception& e) {
    error = *e.what() ? e.what() : "an error without a message";
  } catch (...) {
    error = "an unknown exception";
  }
  if (const std::string first = mpi.agreeOnError(error); !first.empty()) throw Error(first);
}

// Without a budget, bricks of a quarter of each rank's share, so that the k-d subtrees
// can be balanced between ranks.
bricks::BudgetOptions defaultBudget(std::size_t cells, int ranks);

// Throws on every rank when the ranks did not cut the same bricks (the same tree, the
// same counts): their shares and the composite order would not agree. A collective.
void requireSamePartition(const MpiSession& mpi, const bricks::BrickPartition& whole);

}  // namespace ptvr::mpi
