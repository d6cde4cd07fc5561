#include "bricks/BrickResidency.h"

#include <algorithm>

namespace ptvr::bricks {

Residency planResidency(const BrickPartition& partition, const Budget& budget) {
  Residency r;
  const std::size_t n = partition.bricks.size();
  r.resident.assign(n, 1);
  double total = 0, largest = 0;
  for (const Brick& b : partition.bricks) {
    total += gpuBytes(b);
    largest = std::max(largest, gpuBytes(b));
  }
  if (budget.resident <= 0 || total <= budget.resident) {
    r.residentBytes = total;
    return r;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double bytes = gpuBytes(partition.bricks[i]);
    if (r.residentBytes + bytes + largest <= budget.resident) {
      r.residentBytes += bytes;
    } else {
      r.resident[i] = 0;
      ++r.streamed;
      r.slotBytes = std::max(r.slotBytes, bytes);
    }
  }
  return r;
}

}  // namespace ptvr::bricks
