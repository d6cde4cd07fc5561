// Ψ against numerical quadrature in long double, limits and closed forms; the special
// functions against independent long-double evaluations; the table's error.
#include "integration/PartialPreintegration.h"
#include "reference/SegmentIntegral.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

namespace ptvr::ppi {
namespace {

using LD = long double;

// Gauss–Legendre nodes and weights on [0, 1] in long double.
const reference::GaussLegendre01<16, LD>& gl16() { return reference::GaussLegendre01<16, LD>::get(); }

// ∫₀¹ exp(−(a u + (b−a) u²/2)) du: the integrand is negligible (< e^−100) beyond the u
// where the optical depth reaches 100, so [0, u_max] is split into 64 equal parts (the
// exponent changes by ≤ 3.2 on each) with 16-point Gauss–Legendre on each.
LD psiQuadrature(LD a, LD b) {
  const LD d = b - a, c = (a + b) / 2;
  LD uMax = 1;
  if (c > 100) uMax = 200 / (a + std::sqrt(a * a + 200 * d));
  const int parts = 64;
  const LD h = uMax / parts;
  LD sum = 0;
  for (int p = 0; p < parts; ++p)
    for (std::size_t i = 0; i < gl16().x.size(); ++i) {
      const LD u = (p + gl16().x[i]) * h;
      sum += gl16().w[i] * std::exp(-(a * u + d * u * u / 2));
    }
  return sum * h;
}

// F(x) = ∫₀ˣ exp(−s(2x − s)) ds (s = x − t), same splitting.
LD dawsonQuadrature(LD x) {
  LD sMax = x;
  if (x * x > 100) sMax = x - std::sqrt(x * x - 100);  // s(2x − s) = 100
  const int parts = 64;
  const LD h = sMax / parts;
  LD sum = 0;
  for (int p = 0; p < parts; ++p)
    for (std::size_t i = 0; i < gl16().x.size(); ++i) {
      const LD s = (p + gl16().x[i]) * h;
      sum += gl16().w[i] * std::exp(-s * (2 * x - s));
    }
  return sum * h;
}

std::vector<double> depthGrid() {
  return {0,    1e-12, 1e-9, 1e-6, 1e-4, 1e-3, 0.01, 0.05, 0.1,  0.3,  0.49, 0.5,  0.51,
          0.7,  0.99,  1,    1.01, 1.5,  2,    3,    5,    7.5,  10,   20,   50,   100,
          199,  300,   1e3,  3e3,  1e4,  1e5,  1e6};
}

// Pairs (a, b): the full grid, plus |a − b| from 1e-9 to 1e3 around many a, both signs.
std::vector<std::pair<double, double>> testPairs() {
  std::vector<std::pair<double, double>> pairs;
  const auto grid = depthGrid();
  for (double a : grid)
    for (double b : grid) pairs.emplace_back(a, b);
  for (double a : grid)
    for (double delta = 1e-9; delta <= 1e3 * 1.0001; delta *= 10) {
      pairs.emplace_back(a, a + delta);
      pairs.emplace_back(a + delta, a);
      pairs.emplace_back(a, a * (1 + delta));
      pairs.emplace_back(a * (1 + delta), a);
    }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> logx(-8, 6);
  for (int i = 0; i < 2000; ++i) pairs.emplace_back(std::pow(10, logx(rng)), std::pow(10, logx(rng)));
  return pairs;
}

TEST(PartialPreintegration, SpecialFunctionsMatchLongDouble) {
  double worstErfcx = 0, worstDawson = 0, worstErfcxF = 0, worstDawsonF = 0;
  for (double x = 0; x < 200; x = x < 1e-3 ? x + 1e-4 : x * 1.013 + 1e-3) {
    const LD ex = std::exp(LD(x) * LD(x)) * std::erfc(LD(x));
    const LD dx = dawsonQuadrature(x);
    worstErfcx = std::max(worstErfcx, double(std::abs(erfcx(x) - ex) / ex));
    worstErfcxF = std::max(worstErfcxF, double(std::abs(erfcxFloat(float(x)) - ex) / ex));
    if (x > 0) {
      worstDawson = std::max(worstDawson, double(std::abs(dawson(x) - dx) / dx));
      // float: the argument itself is rounded; compare against F at the rounded x.
      const LD dxf = dawsonQuadrature(LD(float(x)));
      worstDawsonF = std::max(worstDawsonF, double(std::abs(dawsonFloat(float(x)) - dxf) / dxf));
    }
  }
  std::printf("special functions, max relative error: erfcx %.2e dawson %.2e | float: "
              "erfcx %.2e dawson %.2e\n", worstErfcx, worstDawson, worstErfcxF, worstDawsonF);
  EXPECT_LT(worstErfcx, 1e-13);
  EXPECT_LT(worstDawson, 1e-13);
  EXPECT_LT(worstErfcxF, 5e-7);
  EXPECT_LT(worstDawsonF, 1e-6);
  EXPECT_EQ(erfcx(0), 1.0);
  EXPECT_EQ(dawson(0), 0.0);
}

TEST(PartialPreintegration, PsiMatchesQuadrature) {
  double worst = 0, worstF = 0;
  double worstA = 0, worstB = 0, worstFA = 0, worstFB = 0;
  for (auto [a, b] : testPairs()) {
    const LD q = psiQuadrature(a, b);
    const double e = double(std::abs(psi(a, b) - q) / q);
    if (e > worst) worst = e, worstA = a, worstB = b;
    // The float version sees its inputs rounded to float: compare at the rounded inputs.
    const float af = float(a), bf = float(b);
    const LD qf = psiQuadrature(af, bf);
    const double ef = double(std::abs(psiFloat(af, bf) - qf) / qf);
    if (ef > worstF) worstF = ef, worstFA = af, worstFB = bf;
  }
  std::printf("psi max relative error vs quadrature: double %.2e (a=%g b=%g), float %.2e "
              "(a=%g b=%g)\n", worst, worstA, worstB, worstF, worstFA, worstFB);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worstF, 1e-5);
}

TEST(PartialPreintegration, PsiWithinBoundsAndFinite) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> odd = {-1, -0.0, 0, 1e-300, 1e-30, 1e30, 1e100, 1e300, inf, nan};
  for (double x : depthGrid()) odd.push_back(x);
  for (double a : odd)
    for (double b : odd) {
      const double p = psi(a, b);
      const float pf = psiFloat(float(a), float(b));
      ASSERT_TRUE(std::isfinite(p)) << a << " " << b;
      ASSERT_TRUE(std::isfinite(pf)) << a << " " << b;
      const double sa = a > 0 ? std::min(a, 1e300) : 0, sb = b > 0 ? std::min(b, 1e300) : 0;
      const double zeta = std::exp(-(sa + sb) / 2);
      EXPECT_GE(p, zeta) << a << " " << b;
      EXPECT_LE(p, 1.0) << a << " " << b;
      EXPECT_GE(pf, float(zeta) * (1 - 1e-6f)) << a << " " << b;
      EXPECT_LE(pf, 1.f) << a << " " << b;
    }
  EXPECT_EQ(psi(0, 0), 1.0);
  EXPECT_EQ(psiFloat(0, 0), 1.f);
}

TEST(PartialPreintegration, PsiLimitsAndClosedForms) {
  // a = b: −expm1(−a)/a
  for (double a : {1e-8, 1e-3, 0.4, 0.6, 1.0, 7.0, 1e3, 1e6})
    EXPECT_NEAR(psi(a, a), -std::expm1(-a) / a, 1e-14 * (-std::expm1(-a) / a)) << a;
  // small a, b: the series 1 − a/3 − b/6 + a²/15 + 3ab/40 + b²/40 (error O(c³))
  for (double a : {0.0, 1e-4, 1e-3})
    for (double b : {0.0, 1e-4, 1e-3}) {
      const double series = 1 - a / 3 - b / 6 + a * a / 15 + 3 * a * b / 40 + b * b / 40;
      EXPECT_NEAR(psi(a, b), series, 1e-9) << a << " " << b;
    }
  // large a: Ψ → 1/a; a → 0 with large b: Ψ → √(π/(2b))
  EXPECT_NEAR(psi(1e6, 1e6) * 1e6, 1.0, 1e-9);
  EXPECT_NEAR(psi(1e6, 0) * 1e6, 1.0, 1e-5);
  EXPECT_NEAR(psi(0, 1e6) / std::sqrt(3.141592653589793 / 2e6), 1.0, 1e-9);
  // continuity across the branch switches (series ↔ closed form at c = 0.5, d = 0)
  for (double a : {0.0, 0.2, 0.5, 0.9, 1.0}) {
    const double b = 1.0 - a;
    EXPECT_NEAR(psi(a * (1 - 1e-12), b * (1 - 1e-12)), psi(a * (1 + 1e-12), b * (1 + 1e-12)),
                1e-11);
  }
  EXPECT_NEAR(psi(10, 10 * (1 + 1e-14)), psi(10, 10 * (1 + 1e-12)), 1e-13);
}

TEST(PartialPreintegration, SegmentColourMatchesQuadrature) {
  // I = ∫ C(t) τ(t) exp(−∫₀ᵗ τ) dt with C and τ linear, by quadrature in long double.
  const glm::dvec3 cf(1.0, 0.2, 0.0), cb(0.0, 0.5, 1.0);
  for (double tf : {0.0, 0.1, 1.0, 4.0, 50.0})
    for (double tb : {0.0, 0.3, 2.0, 80.0})
      for (double length : {0.01, 1.0, 3.0}) {
        const SegmentColor s = integrateLinearSegment(cf, cb, tf, tb, length);
        // quadrature over u in [0, 1], 4096 midpoint-refined GL16 panels
        LD ir = 0, ig = 0, ib = 0;
        const int panels = 4096;
        for (int p = 0; p < panels; ++p)
          for (std::size_t i = 0; i < gl16().x.size(); ++i) {
            const LD u = (p + gl16().x[i]) / panels;
            const LD tau = tf + (tb - tf) * u;
            const LD depth = (tf * u + (tb - tf) * u * u / 2) * length;
            const LD wgt = gl16().w[i] / panels * tau * length * std::exp(-depth);
            ir += wgt * (cf.r + (cb.r - cf.r) * u);
            ig += wgt * (cf.g + (cb.g - cf.g) * u);
            ib += wgt * (cf.b + (cb.b - cf.b) * u);
          }
        EXPECT_NEAR(s.rgb.r, double(ir), 1e-9) << tf << " " << tb << " " << length;
        EXPECT_NEAR(s.rgb.g, double(ig), 1e-9);
        EXPECT_NEAR(s.rgb.b, double(ib), 1e-9);
        EXPECT_NEAR(s.alpha, 1 - std::exp(-(tf + tb) / 2 * length), 1e-15);
      }
  // constant colour and τ: I = C·α exactly
  const SegmentColor c = integrateLinearSegment(cf, cf, 2.0, 2.0, 0.7);
  EXPECT_NEAR(c.rgb.r, c.alpha, 1e-15);
}

TEST(PartialPreintegration, TableError) {
  const PsiTable table(512);
  ASSERT_EQ(table.size(), 512);
  // the axis convention: values[j·n + i] = Ψ(a_i, b_j), front along i
  const double a5 = 5.0 / 511 / (1 - 5.0 / 511), b9 = 9.0 / 511 / (1 - 9.0 / 511);
  EXPECT_NEAR(table.at(5, 9), psi(a5, b9), 1e-7);
  EXPECT_NEAR(table.lookup(a5, b9), psi(a5, b9), 1e-7);
  EXPECT_GT(std::abs(psi(a5, b9) - psi(b9, a5)), 1e-4);  // would catch swapped axes
  double worstAbs = 0, worstAbsModerate = 0;
  double wa = 0, wb = 0;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> logx(-4, 4);
  for (int i = 0; i < 20000; ++i) {
    const double a = std::pow(10, logx(rng)), b = std::pow(10, logx(rng));
    const double e = std::abs(table.lookup(a, b) - psi(a, b));
    if (e > worstAbs) worstAbs = e, wa = a, wb = b;
    if (a < 100 && b < 100) worstAbsModerate = std::max(worstAbsModerate, e);
    const double zeta = std::exp(-(a + b) / 2);
    EXPECT_GE(table.lookup(a, b), zeta);
    EXPECT_LE(table.lookup(a, b), 1.0);
  }
  std::printf("512x512 table, bilinear in gamma: max |dPsi| %.2e over a,b in [1e-4,1e4] "
              "(at a=%g b=%g), %.2e over a,b < 100\n", worstAbs, wa, wb, worstAbsModerate);
  EXPECT_LT(worstAbsModerate, 2e-4);
  EXPECT_LT(worstAbs, 2e-2);
}

}  // namespace
}  // namespace ptvr::ppi
