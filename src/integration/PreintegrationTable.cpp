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

}  // namespace

PreintegrationTable::PreintegrationTable(const TransferFunction& tf, double smin, double smax,
                                         double maxLength, PreintegrationTableConfig config)
    : n_(config.scalarSamples), nl_(config.lengthSamples), smin_(smin), smax_(smax),
      maxLength_(maxLength), axis_(config.lengthAxis) {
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
  texels_.assign(std::size_t(n_) * std::size_t(n_) * std::size_t(nl_), glm::vec4(0.f));
  std::vector<double> lengths(static_cast<std::size_t>(nl_));
  for (int j = 0; j < nl_; ++j) lengths[std::size_t(j)] = axisToLength(double(j) / double(nl_ - 1));
  const double ds = (smax_ - smin_) / double(n_ - 1);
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
      const double sf = smin_ + double(iFront) * ds, sb = smin_ + double(iBack) * ds;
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

SegmentColor PreintegrationTable::lookup(double sFront, double sBack, double length) const {
  // Continuous texel index in [0, size − 1] on each axis (texel centres at integers); NaN
  // reads the first texel.
  auto index = [](double v, int size) {
    return (v > 0.0 ? std::min(v, 1.0) : 0.0) * double(size - 1);
  };
  const double scale = 1.0 / (smax_ - smin_);
  const double x = index((sFront - smin_) * scale, n_);
  const double y = index((sBack - smin_) * scale, n_);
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

}  // namespace ptvr::ppi
