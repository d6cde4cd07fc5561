#include "integration/PartialPreintegration.h"

#include <algorithm>
#include <cmath>

namespace ptvr::ppi {

namespace {

constexpr double kSqrtPi = 1.7724538509055159;
constexpr double kInvSqrtPi = 0.5641895835477563;
// Inputs are capped here: far beyond ζ = 0 (where Ψ ≈ 1/x or √(π/(2x))), small enough
// that a + b and 2·|b − a| stay finite and Ψ ≥ 1/cap stays a normal number (double:
// 1e300; float: 1e37, FLT_MAX is 3.4e38 and FLT_MIN 1.2e-38, and GPUs flush denormals).
// A cap of 1e30 in double used to give Ψ(1e37, 0) = 1e-30 instead of 1e-37 (issue 7).
constexpr double kMaxDepth = 1e300;
constexpr float kMaxDepthFloat = 1e37f;

double sanitise(double x) { return x > 0.0 ? std::min(x, kMaxDepth) : 0.0; }
float sanitise(float x) { return x > 0.f ? std::min(x, kMaxDepthFloat) : 0.f; }

// Taylor series of Ψ around a = b = 0, for c = (a + b)/2 ≤ 0.5 (so a ≤ 1, |h| ≤ 0.5):
//   Ψ = Σₙ (−1)ⁿ/n! Iₙ,  Iₙ = ∫₀¹ uⁿ (a + h·u)ⁿ du = Σₖ C(n,k) a^(n−k) h^k / (n + k + 1)
// with h = (b − a)/2. The n-th term is at most cⁿ/n!; kTerms bounds the truncation error
// (0.5¹⁷/17! ≈ 2e-20).
// kFrom = 1 leaves out the constant term 1 (Ψ − 1, for 1 − Ψ and Ψ − ζ without
// cancellation).
template <class T, int kTerms, int kFrom = 0>
T psiSeries(T a, T h) {
  T apow[kTerms + 1], hpow[kTerms + 1];
  apow[0] = hpow[0] = T(1);
  for (int k = 1; k <= kTerms; ++k) {
    apow[k] = apow[k - 1] * a;
    hpow[k] = hpow[k - 1] * h;
  }
  T sum = T(0);
  T signOverFactorial = T(1);  // (−1)ⁿ/n!
  for (int n = 0; n <= kTerms; ++n) {
    T integral = T(0);
    T binomial = T(1);  // C(n, k)
    for (int k = 0; k <= n; ++k) {
      integral += binomial * apow[n - k] * hpow[k] / T(n + k + 1);
      binomial = binomial * T(n - k) / T(k + 1);
    }
    if (n >= kFrom) sum += signOverFactorial * integral;
    signOverFactorial = -signOverFactorial / T(n + 1);
  }
  return sum;
}

// The same series for float, total degree 8 (truncation ≤ 0.5⁹/9! ≈ 5e-9 for c ≤ 0.5),
// as a polynomial in a and h with the coefficients (−1)^(i+j)/(i!·j!·(i+2j+1)) of aⁱhʲ
// rounded to float (what the GLSL reads), in nested Horner form: no arrays and no
// divisions, which matters in a fragment shader.
// Returned without its constant term (Ψ − 1), as haptPsiSeriesMinusOne.
float psiSeriesMinusOneFloat(float a, float h) {
  const float p0 = a * (-0.5f + a * (0.166666672f + a * (-0.0416666679f + a * (0.00833333377f + a * (-0.00138888892f + a * (0.000198412701f + a * (-2.48015876e-05f + a * (2.75573188e-06f))))))));
  const float p1 = -0.333333343f + a * (0.25f + a * (-0.100000001f + a * (0.027777778f + a * (-0.00595238106f + a * (0.00104166672f + a * (-0.000154320995f + a * (1.9841269e-05f)))))));
  const float p2 = 0.100000001f + a * (-0.0833333358f + a * (0.0357142873f + a * (-0.010416667f + a * (0.00231481483f + a * (-0.000416666677f + a * (6.3131316e-05f))))));
  const float p3 = -0.0238095243f + a * (0.020833334f + a * (-0.00925925933f + a * (0.00277777785f + a * (-0.000631313131f + a * (0.000115740739f)))));
  const float p4 = 0.00462962966f + a * (-0.00416666688f + a * (0.00189393945f + a * (-0.000578703708f + a * (0.000133547015f))));
  const float p5 = -0.000757575734f + a * (0.000694444461f + a * (-0.000320512831f + a * (9.92063506e-05f)));
  const float p6 = 0.000106837608f + a * (-9.92063506e-05f + a * (4.62962962e-05f));
  const float p7 = -1.32275136e-05f + a * (1.24007938e-05f);
  const float p8 = 1.45891693e-06f;
  return p0 + h * (p1 + h * (p2 + h * (p3 + h * (p4 + h * (p5 + h * (p6 + h * (p7 + h * p8)))))));
}

float psiSeriesFloat(float a, float h) { return 1.0f + psiSeriesMinusOneFloat(a, h); }

}  // namespace

// ---------------------------------------------------------------------------------------
double erfcx(double x) {
  if (!(x > 0.0)) return 1.0;
  if (x < 26.0) {
    // exp(x²) with x² split exactly into hi + lo, so the exponential's argument carries
    // no rounding error (it would be amplified by x² otherwise).
    const double hi = x * x;
    const double lo = std::fma(x, x, -hi);
    return std::exp(hi) * (1.0 + lo) * std::erfc(x);
  }
  // Asymptotic series erfcx(x) ~ 1/(x√π)·Σ (−1)ᵏ (2k−1)!!/(2x²)ᵏ; at x ≥ 26 six terms
  // leave < 1e-16.
  const double r = 1.0 / (2.0 * x * x);
  double term = 1.0, sum = 1.0;
  for (int k = 1; k <= 6; ++k) {
    term *= -double(2 * k - 1) * r;
    sum += term;
  }
  return sum * kInvSqrtPi / x;
}

double dawson(double x) {
  if (!(x > 0.0)) return 0.0;
  if (x < 6.0) {
    // F(x) = exp(−x²)·Σ x^(2n+1)/(n!(2n+1)): every term positive, so no cancellation;
    // at x = 6 about 130 terms.
    const double x2 = x * x;
    double q = x, sum = x;
    for (int n = 1; n < 400; ++n) {
      q *= x2 / double(n);
      const double term = q / double(2 * n + 1);
      sum += term;
      if (term < 1e-18 * sum) break;
    }
    return std::exp(-x2) * sum;
  }
  // Asymptotic series F(x) ~ 1/(2x)·Σ (2k−1)!!/(2x²)ᵏ, truncated at its smallest term
  // (≈ e^(−x²) relative, < 1e-15 for x ≥ 6).
  const double r = 1.0 / (2.0 * x * x);
  double term = 1.0, sum = 1.0;
  for (int k = 1; k < 200; ++k) {
    const double next = term * double(2 * k - 1) * r;
    if (next >= term || next < 1e-18) break;
    term = next;
    sum += term;
  }
  return 0.5 * sum / x;
}

float erfcxFloat(float x) {
  x = x > 0.f ? x : 0.f;
  // Press et al., Numerical Recipes (2nd ed.) §6.2, erfcc: erfc(x) = t·exp(−x² + P(t)).
  // The exp(−x²) factor is exact, so t·exp(P(t)) is erfcx with the fit's error.
  const float t = 1.f / (1.f + 0.5f * x);
  const float p =
      -1.26551223f +
      t * (1.00002368f +
           t * (0.37409196f +
                t * (0.09678418f +
                     t * (-0.18628806f +
                          t * (0.27886807f +
                               t * (-1.13520398f +
                                    t * (1.48851587f + t * (-0.82215223f + t * 0.17087277f))))))));
  return t * std::exp(p);
}

float dawsonFloat(float x) {
  x = x > 0.f ? x : 0.f;
  if (x < 0.2f) {
    // Maclaurin series F(x) = x − 2x³/3 + 4x⁵/15 − 8x⁷/105 + …
    const float x2 = x * x;
    return x * (1.f - x2 * (0.666666667f - x2 * (0.266666667f - x2 * 0.0761904762f)));
  }
  if (x > 10.f) {
    // Asymptotic series F(x) ~ 1/(2x)·(1 + r + 3r² + 15r³ + 105r⁴), r = 1/(2x²) ≤ 0.005.
    const float r = 0.5f / (x * x);
    return (0.5f / x) * (1.f + r * (1.f + r * (3.f + r * (15.f + r * 105.f))));
  }
  // Rybicki's method (Rybicki 1989, as described in Numerical Recipes §6.10):
  //   F(x) ≈ (1/√π) Σ_{n odd} exp(−(x − n·h)²)/n,
  // summed over odd n = n0 + m around the even n0 nearest x/h, with x' = x − n0·h:
  //   exp(−(x' − m·h)²) = exp(−x'²)·exp(−m²h²)·E^m,  E = exp(2·x'·h).
  // h = 0.4, |m| ≤ 11; the neglected terms are below exp(−(12·0.4)²) ≈ 1e-10.
  const float n0 = 2.f * std::round(1.25f * x);  // h = 0.4: x/(2h) = 1.25·x
  const float xp = x - n0 * 0.4f;
  const float e = std::exp(0.8f * xp);
  const float e2 = e * e;
  // exp(−m²h²) for m = 1, 3, …, 11
  const float c[6] = {0.852143789f, 0.236927759f, 0.0183156389f,
                      3.93669041e-4f, 2.35257520e-6f, 3.90893843e-9f};
  float em = e;
  float sum = 0.f;
  for (int k = 0; k < 6; ++k) {
    const float m = float(2 * k + 1);
    sum += c[k] * (em / (n0 + m) + 1.f / (em * (n0 - m)));
    em *= e2;
  }
  return 0.564189584f * std::exp(-xp * xp) * sum;
}

// ---------------------------------------------------------------------------------------
double psi(double a, double b) {
  a = sanitise(a);
  b = sanitise(b);
  const double c = 0.5 * (a + b);
  const double zeta = std::exp(-c);
  const double d = b - a;
  double r;
  if (c <= 0.5) {
    r = psiSeries<double, 16>(a, 0.5 * d);
  } else if (std::abs(d) <= 1e-13 * c) {
    // Homogeneous segment; the neglected first-order term is |d|/(2c)·O(1) relative.
    r = -std::expm1(-c) / c;
  } else if (d > 0.0) {
    const double s = std::sqrt(2.0 * d);
    r = (kSqrtPi / s) * (erfcx(a / s) - zeta * erfcx(b / s));
  } else {
    const double s = std::sqrt(-2.0 * d);
    r = (2.0 / s) * (dawson(a / s) - zeta * dawson(b / s));
  }
  return std::clamp(r, zeta, 1.0);
}

float psiFloat(float a, float b) {
  a = sanitise(a);
  b = sanitise(b);
  const float c = 0.5f * (a + b);
  const float zeta = std::exp(-c);
  const float d = b - a;
  float r;
  if (c <= 0.5f) {
    r = psiSeriesFloat(a, 0.5f * d);
  } else if (std::abs(d) <= 1e-6f * c) {
    r = (1.f - zeta) / c;  // c > 0.5: no cancellation in 1 − ζ
  } else if (d > 0.f) {
    const float s = std::sqrt(2.f * d);
    r = (1.77245385f / s) * (erfcxFloat(a / s) - zeta * erfcxFloat(b / s));
  } else {
    const float s = std::sqrt(-2.f * d);
    r = (2.f / s) * (dawsonFloat(a / s) - zeta * dawsonFloat(b / s));
  }
  return std::clamp(r, zeta, 1.f);
}

float oneMinusExpFloat(float c) {
  if (c < 0.1f)
    return c * (1.f - c * (0.5f - c * (0.166666667f - c * (0.0416666667f - c * (0.00833333333f - c * 0.00138888889f)))));
  return 1.f - std::exp(-c);
}

SegmentWeightsFloat segmentWeightsFloat(float a, float b) {
  a = sanitise(a);
  b = sanitise(b);
  const float c = 0.5f * (a + b);
  const float alpha = oneMinusExpFloat(c);
  if (c <= 0.5f) {
    const float s1 = psiSeriesMinusOneFloat(a, 0.5f * (b - a));  // Ψ − 1
    return {std::clamp(-s1, 0.f, alpha), std::clamp(s1 + alpha, 0.f, alpha), alpha};
  }
  const float p = psiFloat(a, b);
  return {1.f - p, p - std::exp(-c), alpha};
}

SegmentColor integrateLinearSegment(const glm::dvec3& colourFront, const glm::dvec3& colourBack,
                                    double tauFront, double tauBack, double length) {
  const double a = std::max(tauFront, 0.0) * std::max(length, 0.0);
  const double b = std::max(tauBack, 0.0) * std::max(length, 0.0);
  const double c = 0.5 * (a + b);
  SegmentColor out;
  out.alpha = -std::expm1(-c);
  if (c <= 0.5) {
    // 1 − Ψ and Ψ − ζ from the series without its constant term: relative precision
    // also when a and b are tiny (1 − Ψ computed as a difference loses it below ~1e-8)
    const double s1 = psiSeries<double, 16, 1>(a, 0.5 * (b - a));  // Ψ − 1
    out.rgb = colourFront * std::clamp(-s1, 0.0, out.alpha) +
              colourBack * std::clamp(s1 + out.alpha, 0.0, out.alpha);
    return out;
  }
  const double p = psi(a, b);
  out.rgb = colourFront * (1.0 - p) + colourBack * (p - std::exp(-c));
  return out;
}

// ---------------------------------------------------------------------------------------
PsiTable::PsiTable(int n) : n_(std::max(n, 2)), values_(std::size_t(n_) * std::size_t(n_)) {
  std::vector<double> x(static_cast<std::size_t>(n_));
  for (int i = 0; i < n_; ++i) {
    const double g = double(i) / double(n_ - 1);
    x[std::size_t(i)] = i == n_ - 1 ? HUGE_VAL : g / (1.0 - g);
  }
  for (int j = 0; j < n_; ++j)
    for (int i = 0; i < n_; ++i) {
      const double a = x[std::size_t(i)], b = x[std::size_t(j)];
      // Ψ → 0 as either depth → ∞ (the table's last row and column).
      values_[std::size_t(j) * std::size_t(n_) + std::size_t(i)] =
          std::isinf(a) || std::isinf(b) ? 0.f : float(psi(a, b));
    }
}

double PsiTable::lookup(double a, double b) const {
  a = sanitise(a);
  b = sanitise(b);
  const double scale = double(n_ - 1);
  const double u = a / (1.0 + a) * scale, v = b / (1.0 + b) * scale;
  const int i = std::min(int(u), n_ - 2), j = std::min(int(v), n_ - 2);
  const double fu = u - double(i), fv = v - double(j);
  const double p0 = (1.0 - fu) * at(i, j) + fu * at(i + 1, j);
  const double p1 = (1.0 - fu) * at(i, j + 1) + fu * at(i + 1, j + 1);
  const double p = (1.0 - fv) * p0 + fv * p1;
  return std::clamp(p, std::exp(-0.5 * (a + b)), 1.0);
}

}  // namespace ptvr::ppi
