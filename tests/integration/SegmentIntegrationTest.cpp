// Splitting a segment at transfer-function breakpoints makes partial pre-integration
// exact for piecewise-linear transfer functions: compare with brute-force quadrature of
// the emission–absorption integral, the transfer function evaluated at every sample.
#include "integration/SegmentIntegration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace ptvr::ppi {
namespace {

// Max 1995 with a midpoint rule on many steps: α and premultiplied colour.
SegmentColor bruteForce(const TransferFunction& tf, double sf, double sb, double length) {
  const int steps = 200000;
  const double h = length / steps;
  double transparency = 1;
  glm::dvec3 colour(0);
  for (int i = 0; i < steps; ++i) {
    const double s = sf + (sb - sf) * (i + 0.5) / steps;
    const glm::dvec4 v = tf.evaluate(s);
    const double tau = v.a / tf.unitDistance();
    const double a = -std::expm1(-tau * h);
    colour += transparency * a * glm::dvec3(v);
    transparency *= 1 - a;
  }
  return {colour, 1 - transparency};
}

TransferFunction peakyTf() {
  // a narrow opacity peak and a colour ramp, breakpoints everywhere inside [0, 1]
  return TransferFunction({{0.0, {0, 0, 1}, 0.0},
                           {0.3, {0, 1, 0}, 0.1},
                           {0.45, {1, 1, 0}, 8.0},
                           {0.5, {1, 0, 0}, 0.2},
                           {0.8, {1, 0, 1}, 1.0},
                           {1.0, {1, 1, 1}, 0.5}},
                          0.5);
}

TEST(SegmentIntegration, ExactForPiecewiseLinearTransferFunctions) {
  const TransferFunction tf = peakyTf();
  double worstSplit = 0, worstAverage = 0;
  for (auto [sf, sb] : {std::pair{0.0, 1.0}, {1.0, 0.0}, {0.2, 0.6}, {0.46, 0.44},
                        {0.45, 0.45}, {-0.5, 1.5}, {0.31, 0.32}})
    for (double length : {0.05, 0.5, 2.0}) {
      const SegmentColor ref = bruteForce(tf, sf, sb, length);
      const SegmentColor got = integrateSegment(tf, sf, sb, length);
      const SegmentColor avg = integrateSegment(tf, sf, sb, length, Integration::AverageTau);
      for (int c = 0; c < 3; ++c) {
        worstSplit = std::max(worstSplit, std::abs(got.rgb[c] - ref.rgb[c]));
        worstAverage = std::max(worstAverage, std::abs(avg.rgb[c] - ref.rgb[c]));
      }
      worstSplit = std::max(worstSplit, std::abs(got.alpha - ref.alpha));
      EXPECT_NEAR(got.alpha, ref.alpha, 1e-7) << sf << " " << sb << " " << length;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got.rgb[c], ref.rgb[c], 1e-7) << sf << " " << sb << " " << length;
    }
  std::printf("segment vs brute force: split+PPI max error %.1e, average-tau %.1e\n",
              worstSplit, worstAverage);
  EXPECT_GT(worstAverage, 1e-3);  // the approximation the exact path improves on
}

TEST(SegmentIntegration, StepsAndEmptySegments) {
  // a step at 0.5: opacity 0 below, 2 above; only the back half emits
  const TransferFunction step({{0.0, {1, 0, 0}, 0.0}, {0.5, {1, 0, 0}, 0.0},
                               {0.5, {0, 1, 0}, 2.0}, {1.0, {0, 1, 0}, 2.0}});
  const SegmentColor s = integrateSegment(step, 0.0, 1.0, 1.0);
  EXPECT_NEAR(s.alpha, 1 - std::exp(-1.0), 1e-14);
  EXPECT_NEAR(s.rgb.g, 1 - std::exp(-1.0), 1e-14);
  EXPECT_NEAR(s.rgb.r, 0.0, 1e-15);
  const SegmentColor none = integrateSegment(step, 0.0, 1.0, 0.0);
  EXPECT_EQ(none.alpha, 0.0);
}

}  // namespace
}  // namespace ptvr::ppi
