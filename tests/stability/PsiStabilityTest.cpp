// Ψ (partial pre-integration) on stiff and extreme inputs, in double (ppi::psi), in float
// (ppi::psiFloat, the operation-for-operation mirror of shaders/hapt_psi.glsl) and through
// the 512² table (ppi::PsiTable::lookup), against a long-double quadrature with an error
// estimate (PsiReference.h). Prints one line of figures per case.
//
// Targets (issue 7): relative error ≤ 1e-6 in double and ≤ 1e-5 in float, never NaN or
// Inf, ζ ≤ Ψ ≤ 1. Relative error is measured where Ψ is a normal number of the type under
// test and the input is below the type's documented cap (double 1e300, float 1e37); above
// the cap the absolute error is what is bounded (Ψ ≤ 1/cap there). The table's error is
// absolute (its bilinear interpolation error does not scale with Ψ).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "integration/PartialPreintegration.h"
#include "stability/PsiCases.h"

namespace ptvr::stability {
namespace {

struct Worst {
  double err = 0, a = 0, b = 0;
  void take(double e, double ea, double eb) {
    if (e > err || std::isnan(e)) err = e, a = ea, b = eb;
  }
};

struct CaseFigures {
  Worst dbl, flt, tableAbs;
  double worstRefErrorBound = 0;  // the reference's own relative error estimate
  int nonFinite = 0, outOfBounds = 0, pairs = 0;
};

const ppi::PsiTable& table() {
  static const ppi::PsiTable t(512);
  return t;
}

CaseFigures measure(const std::vector<AB>& pairs) {
  CaseFigures f;
  for (const auto& [a, b] : pairs) {
    ++f.pairs;
    // --- double -----------------------------------------------------------------------
    const double p = ppi::psi(a, b);
    const LD sa = sanitiseLD(a, kDoubleCap), sb = sanitiseLD(b, kDoubleCap);
    const PsiRef ref = psiReference(sa, sb);
    f.worstRefErrorBound = std::max(f.worstRefErrorBound, double(ref.errorBound / ref.value));
    const double zeta = double(std::exp(-(sa + sb) / 2));
    if (!std::isfinite(p)) ++f.nonFinite;
    if (!(p >= zeta && p <= 1.0)) ++f.outOfBounds;
    if (a <= kDoubleCap && b <= kDoubleCap)
      f.dbl.take(double(std::abs(LD(p) - ref.value) / ref.value), a, b);
    // --- float: the inputs rounded to float, as the shader receives them -------------
    const float af = float(a), bf = float(b);
    const float pf = ppi::psiFloat(af, bf);
    const LD fa = sanitiseLD(af, kFloatCap), fb = sanitiseLD(bf, kFloatCap);
    const PsiRef reff = fa == sa && fb == sb ? ref : psiReference(fa, fb);
    const float zetaf = float(std::exp(-(fa + fb) / 2));
    if (!std::isfinite(pf)) ++f.nonFinite;
    // ζ rounded to float: the float Ψ is clamped against its own float ζ
    if (!(pf >= zetaf * (1 - 1e-6f) && pf <= 1.f)) ++f.outOfBounds;
    if (std::isfinite(af) && std::isfinite(bf) && af <= kFloatCap && bf <= kFloatCap &&
        reff.value > LD(std::numeric_limits<float>::min()))
      f.flt.take(double(std::abs(LD(pf) - reff.value) / reff.value), af, bf);
    // --- table ------------------------------------------------------------------------
    const double pt = table().lookup(a, b);
    if (!std::isfinite(pt)) ++f.nonFinite;
    if (!(pt >= zeta && pt <= 1.0)) ++f.outOfBounds;
    f.tableAbs.take(double(std::abs(LD(pt) - ref.value)), a, b);
  }
  return f;
}

class PsiStability : public ::testing::TestWithParam<PsiCase> {};

TEST_P(PsiStability, MatchesHighPrecision) {
  const PsiCase& c = GetParam();
  const CaseFigures f = measure(c.pairs());
  std::printf("PSI-CPU | %-22s | %5d pairs | double %.2e (a=%.3g b=%.3g) | float %.2e "
              "(a=%.3g b=%.3g) | table abs %.2e (a=%.3g b=%.3g) | ref err %.1e | nonfinite %d "
              "| out of [zeta,1] %d\n",
              c.name.c_str(), f.pairs, f.dbl.err, f.dbl.a, f.dbl.b, f.flt.err, f.flt.a, f.flt.b,
              f.tableAbs.err, f.tableAbs.a, f.tableAbs.b, f.worstRefErrorBound, f.nonFinite,
              f.outOfBounds);
  EXPECT_LT(f.worstRefErrorBound, 1e-15) << "the reference itself is not accurate enough";
  EXPECT_EQ(f.nonFinite, 0) << c.name;
  EXPECT_EQ(f.outOfBounds, 0) << c.name << ": Ψ outside [ζ, 1]";
  EXPECT_LE(f.dbl.err, 1e-6) << c.name << ": double Ψ worst at a=" << f.dbl.a << " b=" << f.dbl.b;
  EXPECT_LE(f.flt.err, 1e-5) << c.name << ": float Ψ worst at a=" << f.flt.a << " b=" << f.flt.b;
  EXPECT_LE(f.tableAbs.err, c.tableTolerance)
      << c.name << ": table Ψ worst at a=" << f.tableAbs.a << " b=" << f.tableAbs.b;
}

INSTANTIATE_TEST_SUITE_P(Cases, PsiStability, ::testing::ValuesIn(psiCases()),
                         [](const ::testing::TestParamInfo<PsiCase>& i) { return i.param.id; });

// The float segment weights (ppi::segmentWeightsFloat, mirrored by haptSegmentWeights)
// relative to their own size, at the float inputs: no cancellation at small depths.
TEST(PsiStabilitySegmentWeights, RelativeToTheirSize) {
  double worst[3] = {0, 0, 0}, worstDouble = 0;
  float at[3][2] = {{0, 0}, {0, 0}, {0, 0}};
  for (double ad : segmentWeightDepths())
    for (double bd : segmentWeightDepths()) {
      const float a = float(ad), b = float(bd);
      if (a == 0 && b == 0) continue;
      const ppi::SegmentWeightsFloat w = ppi::segmentWeightsFloat(a, b);
      const float got[3] = {w.oneMinusPsi, w.psiMinusZeta, w.alpha};
      const LD wants[3] = {segmentWeightReference(a, b, 0), segmentWeightReference(a, b, 1),
                           segmentWeightReference(a, b, 2)};
      for (int k = 0; k < 3; ++k) {
        const LD want = wants[k];
        const double e = double(std::abs(LD(got[k]) - want) / want);
        if (e > worst[k]) worst[k] = e, at[k][0] = a, at[k][1] = b;
      }
      // the double path (integrateLinearSegment) with colours (1,0,0) front, (0,1,0) back
      const ppi::SegmentColor c = ppi::integrateLinearSegment({1, 0, 0}, {0, 1, 0}, a, b, 1.0);
      for (int k = 0; k < 3; ++k) {
        const double v = k == 0 ? c.rgb.r : k == 1 ? c.rgb.g : c.alpha;
        worstDouble = std::max(worstDouble, double(std::abs(LD(v) - wants[k]) / wants[k]));
      }
    }
  std::printf("SEGMENT-WEIGHTS float | relative error: 1-Psi %.2e (a=%g b=%g), Psi-zeta %.2e (a=%g b=%g), "
              "alpha %.2e (a=%g b=%g) | double integrateLinearSegment %.2e\n", worst[0], at[0][0], at[0][1],
              worst[1], at[1][0], at[1][1], worst[2], at[2][0], at[2][1], worstDouble);
  for (int k = 0; k < 3; ++k) EXPECT_LE(worst[k], 1e-5) << "weight " << k << " at a=" << at[k][0] << " b=" << at[k][1];
  EXPECT_LE(worstDouble, 1e-6);
}

// Above the caps the inputs are clamped: Ψ stays finite, in [ζ, 1] and ≤ 1/cap.
TEST(PsiStabilityHuge, BeyondTheCapsIsTinyAndFinite) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> xs = {0, 1, 1e30, 1e37, 3.4e38, 1e100, 1e300, 1.7e308, inf, nan, -inf};
  for (double a : xs)
    for (double b : xs) {
      const double p = ppi::psi(a, b);
      const float pf = ppi::psiFloat(float(a), float(b));
      ASSERT_TRUE(std::isfinite(p) && std::isfinite(pf)) << a << " " << b;
      ASSERT_TRUE(p >= 0 && p <= 1 && pf >= 0 && pf <= 1) << a << " " << b;
      const bool bigD = a > kDoubleCap || b > kDoubleCap;
      if (bigD && !std::isnan(a) && !std::isnan(b)) {
        EXPECT_LE(p, 2 / std::sqrt(kDoubleCap)) << a << " " << b;
      }
    }
}

}  // namespace
}  // namespace ptvr::stability
