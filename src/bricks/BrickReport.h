#pragma once
// The lines `ptvr info --brick-cells N` (or --gpu-memory SIZE) adds about the bricks:
// how many, the budget, cells added by clipping, per-brick cell counts, host and GPU
// bytes per tet, slivers and the partition time. "label: value", values in one column.
#include <string>

#include "bricks/BrickBudget.h"
#include "bricks/BrickPartition.h"

namespace ptvr::bricks {

std::string describePartition(const BrickPartition& partition, const Budget& budget);

}  // namespace ptvr::bricks
