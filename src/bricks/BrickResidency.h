#pragma once
// Which bricks stay resident (their buffers kept between frames) and which stream through
// one slot every frame, in visibility order (issue #18, "beyond GPU memory"). Without a
// resident budget (--brick-cells alone) every brick stays. Under --gpu-memory SIZE
// (bricks/BrickBudget.h): every brick when they all fit SIZE; otherwise bricks, in index
// order, while their bytes plus the largest brick (the streaming slot) fit SIZE, and the
// rest stream. GL-free.
#include <cstddef>
#include <vector>

#include "bricks/BrickBudget.h"
#include "bricks/BrickPartition.h"

namespace ptvr::bricks {

struct Residency {
  std::vector<char> resident;       // per brick: 1 stays, 0 streams
  double residentBytes = 0;         // GpuFootprint of the resident bricks
  double slotBytes = 0;             // the largest streamed brick's (0: none streams)
  std::size_t streamed = 0;         // bricks that stream
};

Residency planResidency(const BrickPartition& partition, const Budget& budget);

// A brick's bytes on the GPU by GpuFootprint.
inline double gpuBytes(const Brick& b) { return GpuFootprint::bytes(b.cells, b.vertices); }

}  // namespace ptvr::bricks
