#include "culling/EmptySpaceCulling.h"

#include <algorithm>
#include <iterator>
#include <string>

#include "core/Error.h"

namespace ptvr {

bool intervalHasOpacity(const TransferFunction& tf, float lo, float hi) {
  const auto& nodes = tf.nodes();
  if (nodes.empty()) return false;
  if (!(lo <= hi)) return true;
  const double a = lo, b = hi;
  if (tf.evaluate(a).a > 0 || tf.evaluate(b).a > 0) return true;
  if (a == b) return false;
  // Nodes with a < x ≤ b. Inside, a node's value is an end limit of a piece on the
  // interval when it is the first (left limit) or the last (value from x on) at its x;
  // at b only the first counts (the pieces right of b are outside).
  auto it = std::upper_bound(nodes.begin(), nodes.end(), a,
                             [](double v, const TransferFunction::Node& n) { return v < n.x; });
  for (; it != nodes.end() && it->x <= b; ++it) {
    const bool firstAtX = it == nodes.begin() || std::prev(it)->x != it->x;
    const bool lastAtX = std::next(it) == nodes.end() || std::next(it)->x != it->x;
    const bool holds = it->x < b ? firstAtX || lastAtX : firstAtX;
    if (holds && it->opacity > 0) return true;
  }
  return false;
}

std::vector<ScalarRange> cellScalarRanges(const TetMesh& mesh, std::span<const float> values) {
  std::vector<ScalarRange> ranges(mesh.tets.size());
  for (std::size_t c = 0; c < mesh.tets.size(); ++c) {
    const Tet& t = mesh.tets[c];
    for (std::uint32_t v : t)
      if (v >= values.size())
        throw Error("cellScalarRanges: " + mesh.sourcePath + ": cell " + std::to_string(c) +
                    " has vertex " + std::to_string(v) + ", but the array has " +
                    std::to_string(values.size()) + " values");
    const float s0 = values[t[0]], s1 = values[t[1]], s2 = values[t[2]], s3 = values[t[3]];
    ranges[c] = {std::min(std::min(s0, s1), std::min(s2, s3)),
                 std::max(std::max(s0, s1), std::max(s2, s3))};
  }
  return ranges;
}

std::vector<std::uint32_t> visibleCells(const TransferFunction& tf,
                                        std::span<const ScalarRange> ranges) {
  std::vector<std::uint32_t> cells;
  for (std::size_t c = 0; c < ranges.size(); ++c)
    if (intervalHasOpacity(tf, ranges[c].lo, ranges[c].hi)) cells.push_back(std::uint32_t(c));
  return cells;
}

bool intervalHoldsIso(std::span<const float> sortedIsoValues, float lo, float hi) {
  // A NaN end holds everything (never cull what the shader would decide on).
  if (!(lo <= hi)) return !sortedIsoValues.empty();
  const auto it = std::lower_bound(sortedIsoValues.begin(), sortedIsoValues.end(), lo);
  return it != sortedIsoValues.end() && *it <= hi;
}

std::vector<std::uint32_t> visibleCells(const TransferFunction& tf,
                                        std::span<const ScalarRange> ranges,
                                        std::span<const float> sortedIsoValues, bool volume) {
  if (volume && sortedIsoValues.empty()) return visibleCells(tf, ranges);
  std::vector<std::uint32_t> cells;
  for (std::size_t c = 0; c < ranges.size(); ++c)
    if ((volume && intervalHasOpacity(tf, ranges[c].lo, ranges[c].hi)) ||
        intervalHoldsIso(sortedIsoValues, ranges[c].lo, ranges[c].hi))
      cells.push_back(std::uint32_t(c));
  return cells;
}

bool sameOpacityCurve(const TransferFunction& a, const TransferFunction& b) {
  const auto& na = a.nodes();
  const auto& nb = b.nodes();
  return std::equal(na.begin(), na.end(), nb.begin(), nb.end(),
                    [](const TransferFunction::Node& p, const TransferFunction::Node& q) {
                      return p.x == q.x && p.opacity == q.opacity;
                    });
}

}  // namespace ptvr
