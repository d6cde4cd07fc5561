// One ray segment through extreme transfer functions (ppi::integrateSegment, the CPU
// mirror of shaders/hapt.frag): full absorption over a huge distance, zero opacity, a step
// between two nearly equal scalars, τ spanning 12 orders of magnitude, against a
// long-double quadrature of I = ∫ C τ exp(−∫τ) dt split at the same breakpoints.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "integration/SegmentIntegration.h"
#include "stability/PsiReference.h"

namespace ptvr::stability {
namespace {

struct RefColour {
  LD r = 0, g = 0, b = 0, alpha = 0;
};

// Front to back over the segment: the scalar runs linearly from sf to sb over `length`;
// each piece between breakpoints is integrated with `panels` Gauss–Legendre panels in
// distance, carrying the optical depth exactly (τ is linear on a piece).
RefColour referenceSegment(const TransferFunction& tf, LD sf, LD sb, LD length, int panels = 256) {
  std::vector<LD> cuts{sf};
  const LD lo = std::min(sf, sb), hi = std::max(sf, sb);
  std::vector<LD> inner;
  for (const auto& n : tf.nodes())
    if (LD(n.x) > lo && LD(n.x) < hi) inner.push_back(n.x);
  if (sf > sb) std::reverse(inner.begin(), inner.end());
  for (LD x : inner) cuts.push_back(x);
  cuts.push_back(sb);
  const auto& g = gaussLegendre20();
  RefColour out;
  LD depth = 0;  // optical depth from the front
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const LD s0 = cuts[k], s1 = cuts[k + 1];
    if (s1 == s0) continue;
    // the piece's linear τ and colour through two points strictly inside it, so a step
    // at either end is read from this piece's side
    const LD q = s0 + (s1 - s0) * 0.25L, r = s0 + (s1 - s0) * 0.75L;
    const glm::dvec4 vq = tf.evaluate(double(q)), vr = tf.evaluate(double(r));
    const LD pieceLength = std::abs(s1 - s0) / std::abs(sb - sf) * length;
    const LD unit = tf.unitDistance();
    // linear in u ∈ [0, 1] along the piece
    auto lin = [&](int c, LD u) { return LD(vq[c]) + (u - 0.25L) * 2 * (LD(vr[c]) - LD(vq[c])); };
    const LD tau0 = lin(3, 0) / unit, tau1 = lin(3, 1) / unit;
    // integrate only up to where the total depth reaches kDepthCut (the rest is < e^−250),
    // with the panels uniform in u over that part: the depth changes by ≤ 2 per panel
    const LD remaining = kDepthCut - depth;
    if (remaining <= 0) break;
    LD uMax = 1;
    const LD pieceDepth = (tau0 + tau1) / 2 * pieceLength;
    if (pieceDepth > remaining) {
      const LD dd = (tau1 - tau0) * pieceLength, a0 = tau0 * pieceLength;  // D(u) = a0·u + dd·u²/2
      uMax = 2 * remaining / (a0 + std::sqrt(std::max<LD>(0, a0 * a0 + 2 * dd * remaining)));
    }
    const LD h = uMax / panels;
    for (int p = 0; p < panels; ++p)
      for (std::size_t i = 0; i < g.x.size(); ++i) {
        const LD u = (LD(p) + g.x[i]) * h;
        const LD tau = tau0 + (tau1 - tau0) * u;
        const LD inside = (tau0 * u + (tau1 - tau0) * u * u / 2) * pieceLength;
        const LD w = g.w[i] * h * pieceLength * tau * std::exp(-(depth + inside));
        out.r += w * lin(0, u);
        out.g += w * lin(1, u);
        out.b += w * lin(2, u);
      }
    depth += pieceDepth;
  }
  out.alpha = -std::expm1(-depth);
  return out;
}

struct SegmentCase {
  const char* name;
  TransferFunction tf;
  double sf, sb, length;
  double tolerance;  // absolute, on every premultiplied channel
};

double worstDifference(const ppi::SegmentColor& c, const RefColour& r) {
  return std::max({std::abs(c.rgb.r - double(r.r)), std::abs(c.rgb.g - double(r.g)),
                   std::abs(c.rgb.b - double(r.b)), std::abs(c.alpha - double(r.alpha))});
}

TEST(SegmentStability, ExtremeTransferFunctions) {
  const glm::dvec3 red(1, 0, 0), blue(0, 0, 1), grey(0.5, 0.5, 0.5);
  std::vector<SegmentCase> cases;
  // opacity 1 per unit distance over 1e6 units: α = 1, colour = C exactly
  cases.push_back({"full absorption, 1e6 units", TransferFunction({{0, red, 1}, {1, blue, 1}}), 0, 1, 1e6, 1e-12});
  cases.push_back({"full absorption, 1e12 units", TransferFunction({{0, red, 1}, {1, blue, 1}}), 1, 0, 1e12, 1e-12});
  cases.push_back({"opacity 1e6 over 1 unit", TransferFunction({{0, red, 1e6}, {1, blue, 1e6}}), 0, 1, 1, 1e-9});
  cases.push_back({"zero opacity", TransferFunction({{0, red, 0}, {1, blue, 0}}), 0, 1, 1e6, 0});
  // a step between two nearly equal scalars: opacity 0 → 5 between 0.5 and 0.5 + 1e-12
  cases.push_back({"step over 1e-12 in s", TransferFunction({{0, red, 0}, {0.5, red, 0}, {0.5 + 1e-12, blue, 5}, {1, grey, 5}}), 0, 1, 1, 1e-9});
  cases.push_back({"step over 1e-12, backwards", TransferFunction({{0, red, 0}, {0.5, red, 0}, {0.5 + 1e-12, blue, 5}, {1, grey, 5}}), 1, 0, 1, 1e-9});
  cases.push_back({"exact step (equal x)", TransferFunction({{0, red, 0}, {0.5, red, 0}, {0.5, blue, 5}, {1, grey, 5}}), 0, 1, 2, 1e-9});
  // segment ending inside the steep ramp
  cases.push_back({"ends inside a 1e-9 ramp", TransferFunction({{0, red, 0}, {0.5, red, 0}, {0.5 + 1e-9, blue, 5}, {1, grey, 5}}), 0, 0.5 + 5e-10, 1, 1e-9});
  // τ from 1e-6 to 1e6 over one segment
  cases.push_back({"tau 1e-6..1e6 ramp", TransferFunction({{0, red, 1e-6}, {1, blue, 1e6}}), 0, 1, 1, 1e-9});
  cases.push_back({"tau 1e6..1e-6 ramp", TransferFunction({{0, red, 1e-6}, {1, blue, 1e6}}), 1, 0, 1, 1e-9});
  cases.push_back({"tau 12 orders, 7 nodes", TransferFunction({{0, red, 1e-6}, {1, grey, 1e-4}, {2, blue, 1e-2}, {3, red, 1}, {4, grey, 1e2}, {5, blue, 1e4}, {6, red, 1e6}}), 0, 6, 1e-3, 1e-9});
  cases.push_back({"tiny tau 1e-6 over 1e-6", TransferFunction({{0, red, 1e-6}, {1, blue, 1e-6}}), 0, 1, 1e-6, 1e-15});
  for (const auto& c : cases) {
    const ppi::SegmentColor got = ppi::integrateSegment(c.tf, c.sf, c.sb, c.length);
    const RefColour want = referenceSegment(c.tf, c.sf, c.sb, c.length);
    const double d = worstDifference(got, want);
    std::printf("SEGMENT | %-28s | rgba %.6g %.6g %.6g %.6g | ref %.6Lg %.6Lg %.6Lg %.6Lg | "
                "max |diff| %.2e\n", c.name, got.rgb.r, got.rgb.g, got.rgb.b, got.alpha, want.r,
                want.g, want.b, want.alpha, d);
    EXPECT_TRUE(std::isfinite(got.rgb.r) && std::isfinite(got.rgb.g) && std::isfinite(got.rgb.b) &&
                std::isfinite(got.alpha)) << c.name;
    EXPECT_LE(d, c.tolerance) << c.name;
    EXPECT_GE(got.alpha, 0.0) << c.name;
    EXPECT_LE(got.alpha, 1.0) << c.name;
    for (int k = 0; k < 3; ++k) EXPECT_GE(got.rgb[k], -1e-15) << c.name << " channel " << k;
  }
}

}  // namespace
}  // namespace ptvr::stability
