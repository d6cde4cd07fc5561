#pragma once
// Exact integration of one cell segment through a piecewise-linear transfer function:
// the scalar is linear along the segment, so the segment is split at every breakpoint it
// crosses; on each piece colour and τ = opacity / unitDistance are linear in distance and
// SegmentIntegral.h integrates the piece exactly. Pieces are composited front to back.
// GL-free.
#include <algorithm>
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/TransferFunction.h"
#include "reference/SegmentIntegral.h"

namespace ptvr::reference {

// Front-to-back compositing of premultiplied pieces; transmittance is kept as a product
// (not as 1 − α) so it stays accurate when the ray becomes nearly opaque.
struct RayAccumulator {
  glm::dvec3 rgb{0.0};
  double transmittance = 1.0;
  std::size_t pieces = 0;

  void add(const PieceResult& p) {
    rgb += transmittance * p.rgb;
    transmittance *= p.transmittance;
    ++pieces;
  }
  // A premultiplied surface (rgb·opacity, opacity), as from shadeIsoSurface().
  void addSurface(const glm::dvec4& c) {
    rgb += transmittance * glm::dvec3(c);
    transmittance *= 1.0 - c.a;
  }
  double alpha() const { return 1.0 - transmittance; }
};

class LinearTransferTable {
public:
  LinearTransferTable() = default;
  explicit LinearTransferTable(const TransferFunction& tf) {
    const double unit = tf.unitDistance();
    for (const auto& n : tf.nodes()) {
      x_.push_back(n.x);
      rgb_.push_back(n.rgb);
      tau_.push_back(n.opacity / unit);
    }
  }

  bool empty() const { return x_.empty(); }

  // Integrates a segment of `length` whose scalar goes linearly from s0 to s1.
  void integrate(double length, double s0, double s1, RayAccumulator& acc) const {
    if (!(length > 0) || x_.empty()) return;
    if (s0 == s1) {
      const std::size_t k = intervalOf(s0);
      addPiece(k, length, s0, s0, acc);
      return;
    }
    // Breakpoints strictly inside (min, max), visited in the direction of travel.
    const double lo = std::min(s0, s1), hi = std::max(s0, s1);
    const auto first = std::upper_bound(x_.begin(), x_.end(), lo) - x_.begin();
    const auto last = std::lower_bound(x_.begin(), x_.end(), hi) - x_.begin();  // exclusive
    const double inv = 1.0 / (s1 - s0);
    double uPrev = 0.0, sPrev = s0;
    auto piece = [&](double u, double s) {
      const double len = (u - uPrev) * length;
      if (len > 0) addPiece(intervalOf(0.5 * (sPrev + s)), len, sPrev, s, acc);
      uPrev = u;
      sPrev = s;
    };
    if (s1 > s0) {
      for (auto j = first; j < last; ++j) piece((x_[j] - s0) * inv, x_[j]);
    } else {
      for (auto j = last; j-- > first;) piece((x_[j] - s0) * inv, x_[j]);
    }
    piece(1.0, s1);
  }

private:
  // Interval k (1..n−1) lies between nodes k−1 and k; 0 and n are the clamped ends.
  std::size_t intervalOf(double s) const {
    return std::size_t(std::upper_bound(x_.begin(), x_.end(), s) - x_.begin());
  }
  void evaluate(std::size_t k, double s, glm::dvec3& rgb, double& tau) const {
    if (k == 0 || k >= x_.size()) {
      const std::size_t i = k == 0 ? 0 : x_.size() - 1;
      rgb = rgb_[i];
      tau = tau_[i];
      return;
    }
    const double w = x_[k] - x_[k - 1];
    const double f = w > 0 ? std::clamp((s - x_[k - 1]) / w, 0.0, 1.0) : 1.0;
    rgb = rgb_[k - 1] + f * (rgb_[k] - rgb_[k - 1]);
    tau = tau_[k - 1] + f * (tau_[k] - tau_[k - 1]);
  }
  void addPiece(std::size_t k, double len, double sFront, double sBack,
                RayAccumulator& acc) const {
    glm::dvec3 cf, cb;
    double tf, tb;
    evaluate(k, sFront, cf, tf);
    evaluate(k, sBack, cb, tb);
    acc.add(integrateLinearPiece(len, tf, tb, cf, cb));
  }

  std::vector<double> x_;
  std::vector<glm::dvec3> rgb_;
  std::vector<double> tau_;
};

}  // namespace ptvr::reference
