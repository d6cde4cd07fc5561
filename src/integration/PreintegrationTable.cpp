#include "integration/PreintegrationTable.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include <omp.h>

#include "core/Error.h"
#include "integration/SegmentIntegration.h"

namespace ptvr::ppi {

namespace {

// Below this optical depth over the whole axis the log axis is linear to 5e-7.
constexpr double kLinearLogDepth = 1e-6;

// One linear piece of a segment: (rgb, τ) at its two ends and its share of the length.
struct Piece {
  glm::dvec4 front, back;
  double fraction;
};

// The transfer function's (rgb, τ) at s on the linear piece that contains `inside`, so a
// step (two nodes at one x) is read from the correct side; as integrateSegment reads it.
glm::dvec4 valueOnPiece(const TransferFunction& tf, double s, double inside) {
  const auto& nodes = tf.nodes();
  auto value = [&](const TransferFunction::Node& n) {
    return glm::dvec4(n.rgb, n.opacity / tf.unitDistance());
  };
  if (nodes.empty()) return glm::dvec4(0.0);
  if (inside <= nodes.front().x) return value(nodes.front());
  if (inside >= nodes.back().x) return value(nodes.back());
  auto it = std::upper_bound(nodes.begin(), nodes.end(), inside,
                             [](double x, const TransferFunction::Node& n) { return x < n.x; });
  const double w = (s - (it - 1)->x) / (it->x - (it - 1)->x);
  return value(*(it - 1)) + std::clamp(w, 0.0, 1.0) * (value(*it) - value(*(it - 1)));
}

// The pieces of sFront → sBack from front to back, split where integrateSegment splits.
void splitSegment(const TransferFunction& tf, double sFront, double sBack,
                  std::vector<double>& cuts, std::vector<Piece>& pieces) {
  pieces.clear();
  if (sFront == sBack) {
    const glm::dvec4 v = valueOnPiece(tf, sFront, sFront);
    pieces.push_back({v, v, 1.0});
    return;
  }
  const double lo = std::min(sFront, sBack), hi = std::max(sFront, sBack);
  cuts.assign(1, sFront);
  for (const auto& n : tf.nodes())
    if (n.x > lo && n.x < hi && n.x != cuts.back()) cuts.push_back(n.x);
  if (sFront > sBack) std::reverse(cuts.begin() + 1, cuts.end());
  cuts.push_back(sBack);
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double s0 = cuts[k], s1 = cuts[k + 1], mid = 0.5 * (s0 + s1);
    pieces.push_back({valueOnPiece(tf, s0, mid), valueOnPiece(tf, s1, mid),
                      std::abs(s1 - s0) / (hi - lo)});
  }
}

// The segment of `length` made of `pieces`: Moreland & Angel eq. 8 per piece with Ψ in
// float, composited front to back.
SegmentColor integratePieces(const std::vector<Piece>& pieces, double length) {
  SegmentColor acc;
  for (const Piece& p : pieces) {
    if (p.front.a == 0.0 && p.back.a == 0.0) continue;  // ζ = Ψ = 1: contributes nothing
    const double a = p.front.a * p.fraction * length, b = p.back.a * p.fraction * length;
    const double zeta = std::exp(-0.5 * (a + b));
    const double psi = std::clamp(double(psiFloat(float(a), float(b))), zeta, 1.0);
    SegmentColor piece;
    piece.rgb = glm::dvec3(p.front) * (1.0 - psi) + glm::dvec3(p.back) * (psi - zeta);
    piece.alpha = -std::expm1(-0.5 * (a + b));
    acc = compositeUnder(acc, piece);
    if (1.0 - acc.alpha < 1e-7) break;  // what lies behind changes the texel by < 1e-7
  }
  return acc;
}

// The knots (s, a) of ScalarAxis::Adapted (PreintegrationTable.h), or the two of Uniform
// when the breakpoints inside the range are too many for the samples or the shader.
std::vector<glm::dvec2> scalarKnots(const TransferFunction& tf, double smin, double smax, int n, ScalarAxis axis) {
  std::vector<double> x = {smin};
  if (axis == ScalarAxis::Adapted)
    for (const auto& node : tf.nodes())
      if (node.x > smin && node.x < smax && node.x != x.back()) x.push_back(node.x);
  x.push_back(smax);
  const std::size_t m = x.size() - 1;  // intervals between knots
  if (m - 1 > std::size_t(PreintegrationTable::kMaxInteriorKnots) || m > std::size_t(n - 1)) x = {smin, smax};
  if (x.size() == 2) return {{smin, 0.0}, {smax, 1.0}};
  // Each interval's share: a third by extent, a third by opacity change, a third by the
  // colour change where the interval is not transparent (a term without any change drops).
  std::vector<double> extent(m), opacity(m), colour(m);
  for (std::size_t k = 0; k < m; ++k) {
    const double mid = 0.5 * (x[k] + x[k + 1]);
    const glm::dvec4 a = valueOnPiece(tf, x[k], mid), b = valueOnPiece(tf, x[k + 1], mid);
    extent[k] = x[k + 1] - x[k];
    opacity[k] = std::abs(b.a - a.a);
    colour[k] = a.a > 0.0 || b.a > 0.0 ? std::abs(b.r - a.r) + std::abs(b.g - a.g) + std::abs(b.b - a.b) : 0.0;
  }
  std::vector<double> share(m, 0.0);
  int terms = 0;
  for (const std::vector<double>* term : {&extent, &opacity, &colour}) {
    double total = 0.0;
    for (double v : *term) total += v;
    if (!(total > 0.0)) continue;
    ++terms;
    for (std::size_t k = 0; k < m; ++k) share[k] += (*term)[k] / total;
  }
  // One sample interval each, the rest by share (largest remainder, ties to the lower k).
  const int spare = n - 1 - int(m);
  std::vector<int> intervals(m, 1);
  std::vector<std::pair<double, std::size_t>> remainders;
  int given = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const double want = spare * share[k] / terms;
    intervals[k] += int(want);
    given += int(want);
    remainders.push_back({want - std::floor(want), k});
  }
  std::stable_sort(remainders.begin(), remainders.end(), [](const auto& p, const auto& q) { return p.first > q.first; });
  for (int i = 0; i < spare - given; ++i) ++intervals[remainders[std::size_t(i)].second];
  std::vector<glm::dvec2> knots;
  int at = 0;
  for (std::size_t k = 0; k <= m; ++k) {
    knots.push_back({x[k], double(at) / double(n - 1)});
    if (k < m) at += intervals[k];
  }
  knots.back().y = 1.0;  // at == n − 1 here
  return knots;
}

}  // namespace

PreintegrationTable::PreintegrationTable(const TransferFunction& tf, double smin, double smax,
                                         double maxLength, PreintegrationTableConfig config)
    : n_(config.scalarSamples), nl_(config.lengthSamples), smin_(smin), smax_(smax),
      maxLength_(maxLength), axis_(config.lengthAxis), scalarAxis_(config.scalarAxis) {
  const std::string where = "PreintegrationTable: ";
  if (!std::isfinite(smin) || !std::isfinite(smax) || !(smin < smax))
    throw Error(where + "scalar range [" + std::to_string(smin) + ", " + std::to_string(smax) +
                "] is empty or not finite");
  if (!std::isfinite(maxLength) || !(maxLength > 0.0))
    throw Error(where + "maxLength " + std::to_string(maxLength) + " must be positive and finite");
  if (n_ < 2 || nl_ < 2)
    throw Error(where + "scalarSamples " + std::to_string(n_) + " and lengthSamples " +
                std::to_string(nl_) + " must both be at least 2");
  if (axis_ == LengthAxis::Log) {
    for (const auto& node : tf.nodes()) k_ = std::max(k_, node.opacity / tf.unitDistance());
    if (k_ * maxLength_ < kLinearLogDepth) k_ = 0.0;
  }

  const auto start = std::chrono::steady_clock::now();
  for (const auto& node : tf.nodes())
    if (breakpoints_.empty() || node.x != breakpoints_.back()) breakpoints_.push_back(node.x);
  knots_ = scalarKnots(tf, smin_, smax_, n_, scalarAxis_);
  if (knots_.size() == 2) scalarAxis_ = ScalarAxis::Uniform;
  samples_.resize(std::size_t(n_));
  for (std::size_t k = 0; k + 1 < knots_.size(); ++k) {
    const int i0 = int(std::lround(knots_[k].y * (n_ - 1))), i1 = int(std::lround(knots_[k + 1].y * (n_ - 1)));
    for (int i = i0; i <= i1; ++i)  // knot k's own sample is its s exactly
      samples_[std::size_t(i)] = i == i0   ? knots_[k].x
                                 : i == i1 ? knots_[k + 1].x
                                           : knots_[k].x + (knots_[k + 1].x - knots_[k].x) * double(i - i0) / double(i1 - i0);
  }
  texels_.assign(std::size_t(n_) * std::size_t(n_) * std::size_t(nl_), glm::vec4(0.f));
  std::vector<double> lengths(static_cast<std::size_t>(nl_));
  for (int j = 0; j < nl_; ++j) lengths[std::size_t(j)] = axisToLength(double(j) / double(nl_ - 1));
  const int threads = config.threads > 0 ? config.threads : omp_get_max_threads();
  const int rows = n_ * n_;
  // One (s_front, s_back) pair per iteration, all lengths: rows cost differently (the
  // number of breakpoints between s_front and s_back), hence the dynamic schedule.
  const bool fast = config.build == PreintegrationBuild::Fast;
#pragma omp parallel num_threads(threads)
  {
    std::vector<double> cuts;
    std::vector<Piece> pieces;
#pragma omp for schedule(dynamic, 16)
    for (int row = 0; row < rows; ++row) {
      const int iFront = row % n_, iBack = row / n_;
      const double sf = samples_[std::size_t(iFront)], sb = samples_[std::size_t(iBack)];
      if (fast) splitSegment(tf, sf, sb, cuts, pieces);
      for (int j = 1; j < nl_; ++j) {  // j = 0: length 0, transparent
        const double l = lengths[std::size_t(j)];
        const SegmentColor c = fast ? integratePieces(pieces, l) : integrateSegment(tf, sf, sb, l);
        texels_[(std::size_t(j) * std::size_t(n_) + std::size_t(iBack)) * std::size_t(n_) +
                std::size_t(iFront)] = glm::vec4(glm::vec3(c.rgb), float(c.alpha));
      }
    }
  }
  buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double PreintegrationTable::lengthToAxis(double length) const {
  const double l = std::clamp(length, 0.0, maxLength_);
  switch (axis_) {
    case LengthAxis::Linear: return l / maxLength_;
    case LengthAxis::Sqrt: return std::sqrt(l / maxLength_);
    case LengthAxis::Log:
      return k_ > 0.0 ? std::log1p(k_ * l) / std::log1p(k_ * maxLength_) : l / maxLength_;
  }
  return 0.0;
}

double PreintegrationTable::axisToLength(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  switch (axis_) {
    case LengthAxis::Linear: return u * maxLength_;
    case LengthAxis::Sqrt: return u * u * maxLength_;
    case LengthAxis::Log:
      return k_ > 0.0 ? std::expm1(u * std::log1p(k_ * maxLength_)) / k_ : u * maxLength_;
  }
  return 0.0;
}

glm::vec4 PreintegrationTable::shaderAxes() const {
  const double w = axis_ == LengthAxis::Log && k_ > 0.0 ? 1.0 / std::log1p(k_ * maxLength_)
                                                        : 1.0 / maxLength_;
  return glm::vec4(float(smin_), float(1.0 / (smax_ - smin_)), float(k_), float(w));
}

double PreintegrationTable::scalarToAxis(double s) const {
  if (!(s > smin_)) return 0.0;  // NaN too
  if (s >= smax_) return 1.0;
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), s,
                                   [](double v, const glm::dvec2& k) { return v < k.x; });
  const glm::dvec2 &k0 = *(it - 1), &k1 = *it;
  return k0.y + (k1.y - k0.y) * ((s - k0.x) / (k1.x - k0.x));
}

int PreintegrationTable::shaderKnotSlots(int nodeCount) {
  return std::min(std::max(nodeCount, 0), kMaxInteriorKnots) + 2;
}

std::vector<glm::vec2> PreintegrationTable::shaderKnots(int slots) const {
  if (slots < int(knots_.size()))
    throw Error("PreintegrationTable: " + std::to_string(knots_.size()) + " scalar-axis knots do not fit " +
                std::to_string(slots) + " shader slots");
  std::vector<glm::vec2> out;
  for (const glm::dvec2& k : knots_) out.emplace_back(float(k.x), float(k.y));
  out.resize(std::size_t(slots), out.back());
  return out;
}

SegmentColor PreintegrationTable::lookup(double sFront, double sBack, double length) const {
  // Continuous texel index in [0, size − 1] on each axis (texel centres at integers); NaN
  // reads the first texel.
  auto index = [](double v, int size) {
    return (v > 0.0 ? std::min(v, 1.0) : 0.0) * double(size - 1);
  };
  const double x = index(scalarToAxis(sFront), n_);
  const double y = index(scalarToAxis(sBack), n_);
  const double z = index(lengthToAxis(length), nl_);
  const int x0 = std::min(int(x), n_ - 2), y0 = std::min(int(y), n_ - 2),
            z0 = std::min(int(z), nl_ - 2);
  const double fx = x - x0, fy = y - y0, fz = z - z0;
  glm::dvec4 acc(0.0);
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const double w = (dx ? fx : 1.0 - fx) * (dy ? fy : 1.0 - fy) * (dz ? fz : 1.0 - fz);
        acc += w * glm::dvec4(at(x0 + dx, y0 + dy, z0 + dz));
      }
  SegmentColor out;
  out.rgb = glm::dvec3(acc);
  out.alpha = acc.a;
  return out;
}

SegmentColor PreintegrationTable::integrate(double sFront, double sBack, double length) const {
  const double lo = std::min(sFront, sBack), hi = std::max(sFront, sBack);
  if (!(lo < hi)) return lookup(sFront, sBack, length);  // one scalar, or NaN: no pieces to split
  const double perScalar = length / (hi - lo);
  // The breakpoints strictly inside, in the direction of travel.
  auto first = std::upper_bound(breakpoints_.begin(), breakpoints_.end(), lo);
  auto last = std::lower_bound(breakpoints_.begin(), breakpoints_.end(), hi);
  std::vector<double> cuts(first, last);
  if (sFront > sBack) std::reverse(cuts.begin(), cuts.end());
  cuts.push_back(sBack);
  SegmentColor acc;
  double s0 = sFront;
  for (double s1 : cuts) {
    acc = compositeUnder(acc, lookup(s0, s1, std::abs(s1 - s0) * perScalar));
    s0 = s1;
  }
  return acc;
}

}  // namespace ptvr::ppi
