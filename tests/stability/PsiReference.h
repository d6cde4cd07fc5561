#pragma once
// A high-precision Ψ for the stability tests, independent of src/hapt: composite
// Gauss–Legendre in long double over the part of [0, 1] where the optical depth is below
// kDepthCut, with an error estimate from halving the panels.
//   Ψ(a, b) = ∫₀¹ exp(−(a·u + d·u²/2)) du,  d = b − a
// The depth a·u + d·u²/2 increases monotonically on [0, 1] (its slope a(1 − u) + b·u is
// ≥ 0), so beyond the u where it reaches kDepthCut the integrand is < e^−kDepthCut and the
// neglected tail is below e^−kDepthCut relative to Ψ ≥ ∫₀^{u_cut} … (see psiReference).
#include <cmath>
#include <vector>

#include "reference/SegmentIntegral.h"

namespace ptvr::stability {

using LD = long double;

// Gauss–Legendre nodes/weights on [0, 1], in long double.
inline const reference::GaussLegendre01<20, LD>& gaussLegendre20() {
  return reference::GaussLegendre01<20, LD>::get();
}

struct PsiRef {
  LD value;      // Ψ
  LD errorBound; // |Q(panels) − Q(panels/2)|, an estimate of the quadrature error of Q(panels/2)
};

constexpr LD kDepthCut = 250;  // e^−250 ≈ 2.7e−109: far below any tolerance here

inline LD psiQuadrature(LD a, LD b, int panels) {
  const LD d = b - a;
  // u where the depth reaches kDepthCut: a·u + d·u²/2 = D  →  u = 2D/(a + √(a² + 2dD))
  LD uMax = 1;
  if ((a + b) / 2 > kDepthCut) uMax = std::min<LD>(1, 2 * kDepthCut / (a + std::sqrt(a * a + 2 * d * kDepthCut)));
  const LD h = uMax / LD(panels);
  const auto& g = gaussLegendre20();
  LD sum = 0;
  for (int p = 0; p < panels; ++p)
    for (std::size_t i = 0; i < g.x.size(); ++i) {
      const LD u = (LD(p) + g.x[i]) * h;
      sum += g.w[i] * std::exp(-(a * u + d * u * u / 2));
    }
  return sum * h;
}

// Inputs are the exact values the code under test saw (already sanitised: finite, ≥ 0).
// 32 panels of 20 points (the depth changes by ≤ 16 per panel; Gauss–Legendre's error
// there is below 1e-20), checked against 16.
inline PsiRef psiReference(LD a, LD b) {
  const LD fine = psiQuadrature(a, b, 32), coarse = psiQuadrature(a, b, 16);
  return {fine, std::abs(fine - coarse)};
}

// The weights of a segment, in long double, without cancellation: which = 0: 1 − Ψ =
// ∫₀¹ −expm1(−D(u)) du; 1: Ψ − ζ = ∫₀¹ e^{−D(u)}·(−expm1(D(u) − D(1))) du; 2: α = −expm1(−D(1)),
// D(u) = a·u + (b − a)·u²/2. For the small and moderate depths where cancellation matters
// (a, b ≤ 100: 64 panels change D by ≤ 1.6 each).
inline LD segmentWeightReference(LD a, LD b, int which) {
  const LD d = b - a, total = (a + b) / 2;
  if (which == 2) return -std::expm1(-total);
  const auto& g = gaussLegendre20();
  LD sum = 0;
  const int panels = 64;
  for (int p = 0; p < panels; ++p)
    for (std::size_t i = 0; i < g.x.size(); ++i) {
      const LD u = (LD(p) + g.x[i]) / panels;
      const LD depth = a * u + d * u * u / 2;
      sum += g.w[i] * (which == 1 ? std::exp(-depth) * -std::expm1(depth - total) : -std::expm1(-depth));
    }
  return sum / panels;
}

// 0 and 10^(k/4) from 1e-10 to 100: the depths of the segment-weight tests.
inline std::vector<double> segmentWeightDepths() {
  std::vector<double> xs = {0.0};
  for (int k = -40; k <= 8; ++k) xs.push_back(std::pow(10.0, k / 4.0));
  for (double x : {0.499, 0.5, 0.501, 0.0999, 0.1, 0.1001}) xs.push_back(x);
  return xs;
}

// The same inputs sanitised the way the code under test documents it (NaN/negative → 0,
// above kMax → kMax).
inline LD sanitiseLD(LD x, LD kMax) { return x > 0 ? std::min(x, kMax) : LD(0); }

}  // namespace ptvr::stability
