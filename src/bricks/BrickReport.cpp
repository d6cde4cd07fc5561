#include "bricks/BrickReport.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <utility>
#include <vector>

#include "bricks/BrickResidency.h"
#include "bricks/PlaneSplit.h"
#include "io/NumberFormat.h"

namespace ptvr::bricks {

namespace {

using io::mib;
using io::withCommas;

// Bricks listed one by one up to this many; above it, the smallest, median and largest.
constexpr std::size_t kListedBricks = 32;

std::string num(double v, const char* format = "%.6g") {
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string box(const Brick& b) {
  return "x [" + num(b.lo.x) + ", " + num(b.hi.x) + "] y [" + num(b.lo.y) + ", " + num(b.hi.y) +
         "] z [" + num(b.lo.z) + ", " + num(b.hi.z) + "]";
}

}  // namespace

std::string describePartition(const BrickPartition& partition, const Budget& budget) {
  std::vector<std::pair<std::string, std::string>> rows;
  auto row = [&](std::string label, std::string value) { rows.emplace_back(std::move(label), std::move(value)); };
  const PartitionStats& s = partition.stats;
  row("bricks", withCommas(partition.bricks.size()) + "  (budget: " + budget.description + ")");
  if (s.overBudget > 0)
    row("over budget", withCommas(s.overBudget) + " bricks could not be split to the budget");
  const double added = s.sourceCells ? 100.0 * double(s.cellsAdded()) / double(s.sourceCells) : 0;
  row("cells added by clipping", withCommas(s.cellsAdded()) + " (+" + num(added, "%.2f") + "%): " +
                                     withCommas(s.cutCells) + " cells cut, " + withCommas(s.newVertices) +
                                     " vertices made on cut edges");
  if (s.cutCells == 0)
    row("slivers", "none (no cell was cut)");
  else
    row("slivers", withCommas(s.slivers) + " pieces under " + num(SplitResult::kSliverRatio) +
                       " of their cell's shape, volume / longest edge³ (the worst " +
                       num(s.minShapeRatio, "%.3g") + "); " + withCommas(s.snappedVertices) +
                       " vertices within " + num(SplitResult::kSnapRatio) + " of a cut edge from a plane taken as on it");
  std::vector<std::size_t> counts;
  double hostBytes = 0, gpuBytes = 0, largestGpu = 0;
  for (const Brick& b : partition.bricks) {
    counts.push_back(b.cells);
    if (b.mesh) hostBytes += double(b.mesh->hostBytes());
    const double gpu = GpuFootprint::bytes(b.cells, b.vertices);
    gpuBytes += gpu;
    largestGpu = std::max(largestGpu, gpu);
  }
  if (partition.bricks.size() <= kListedBricks) {
    for (std::size_t i = 0; i < partition.bricks.size(); ++i) {
      const Brick& b = partition.bricks[i];
      // Built with appends: `"#" + string` trips GCC 12's -Wrestrict false positive.
      std::string line = "#";
      line += std::to_string(i) + ": " + withCommas(b.cells) + " cells, " +
              withCommas(b.vertices) + " vertices, " + box(b);
      row(i == 0 ? "brick cells" : "", line);
    }
  } else {
    std::vector<std::size_t> sorted = counts;
    std::sort(sorted.begin(), sorted.end());
    row("brick cells", "min " + withCommas(sorted.front()) + ", median " +
                           withCommas(sorted[sorted.size() / 2]) + ", max " + withCommas(sorted.back()));
  }
  const double cells = double(std::max<std::size_t>(s.cells, 1));
  row("host bytes per tet", num(hostBytes / cells, "%.1f") + " in bricks (TetMesh::hostBytes: what each holds now)");
  row("GPU bytes per tet", num(gpuBytes / cells, "%.1f") + " (largest brick " + mib(largestGpu) +
                               " resident, all bricks " + mib(gpuBytes) + ")");
  // What stays resident and what streams under this budget (bricks/BrickResidency.h).
  const Residency r = planResidency(partition, budget);
  if (r.streamed == 0)
    row("resident", "every brick (" + mib(r.residentBytes) + " on the GPU)");
  else
    row("resident", withCommas(partition.bricks.size() - r.streamed) + " bricks, " + mib(r.residentBytes) +
                        "; streamed every frame: " + withCommas(r.streamed) + " bricks through a slot of " +
                        mib(r.slotBytes));
  row("partition time", num(s.seconds, "%.3f") + " s");

  std::size_t width = 0;
  for (const auto& r : rows) width = std::max(width, r.first.size());
  std::ostringstream os;
  for (const auto& [label, value] : rows)
    os << label << (label.empty() ? "  " : ": ") << std::string(width - label.size(), ' ') << value << "\n";
  return os.str();
}

}  // namespace ptvr::bricks
