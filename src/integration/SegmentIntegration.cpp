#include "integration/SegmentIntegration.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ptvr::ppi {

namespace {

// The transfer function's (rgb, τ) at s, read on the linear piece that contains
// `inside` (a point strictly inside the sub-segment), so that a step in the transfer
// function (two nodes at one x) is read from the correct side.
glm::dvec4 evaluateOnPiece(const TransferFunction& tf, double s, double inside) {
  const auto& nodes = tf.nodes();
  const double unit = tf.unitDistance();
  auto value = [&](const TransferFunction::Node& n) {
    return glm::dvec4(n.rgb, n.opacity / unit);
  };
  if (nodes.empty()) return glm::dvec4(0.0);
  if (inside <= nodes.front().x) return value(nodes.front());
  if (inside >= nodes.back().x) return value(nodes.back());
  auto it = std::upper_bound(nodes.begin(), nodes.end(), inside,
                             [](double x, const TransferFunction::Node& n) { return x < n.x; });
  const auto& hi = *it;
  const auto& lo = *(it - 1);
  const double w = (s - lo.x) / (hi.x - lo.x);
  return value(lo) + std::clamp(w, 0.0, 1.0) * (value(hi) - value(lo));
}

SegmentColor integratePiece(const glm::dvec4& front, const glm::dvec4& back, double length,
                            Integration integration) {
  if (integration == Integration::PartialPreintegration)
    return integrateLinearSegment(glm::dvec3(front), glm::dvec3(back), front.a, back.a, length);
  SegmentColor out;
  out.alpha = -std::expm1(-0.5 * (front.a + back.a) * length);
  out.rgb = 0.5 * (glm::dvec3(front) + glm::dvec3(back)) * out.alpha;
  return out;
}

}  // namespace

SegmentColor integrateSegment(const TransferFunction& tf, double sFront, double sBack,
                              double length, Integration integration) {
  length = std::max(length, 0.0);
  if (!(length > 0.0) || tf.nodes().empty()) return {};
  // Cut points from front to back: the ends and every breakpoint strictly between.
  std::vector<double> cuts{sFront};
  const double lo = std::min(sFront, sBack), hi = std::max(sFront, sBack);
  for (const auto& n : tf.nodes())
    if (n.x > lo && n.x < hi && n.x != cuts.back()) cuts.push_back(n.x);
  if (sFront > sBack) std::reverse(cuts.begin() + 1, cuts.end());
  cuts.push_back(sBack);

  if (sFront == sBack) {
    const glm::dvec4 v = evaluateOnPiece(tf, sFront, sFront);
    return integratePiece(v, v, length, integration);
  }
  const double perScalar = length / (hi - lo);
  SegmentColor acc;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double s0 = cuts[k], s1 = cuts[k + 1];
    const double mid = 0.5 * (s0 + s1);
    const SegmentColor piece = integratePiece(evaluateOnPiece(tf, s0, mid),
                                              evaluateOnPiece(tf, s1, mid),
                                              std::abs(s1 - s0) * perScalar, integration);
    acc = compositeUnder(acc, piece);
  }
  return acc;
}

}  // namespace ptvr::ppi
