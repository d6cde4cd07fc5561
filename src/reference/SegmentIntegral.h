#pragma once
// The emission–absorption integral (Max 1995, "Optical Models for Direct Volume
// Rendering", eq. for emission + absorption) over one piece of a ray on which both the
// attenuation τ and the colour C are linear in distance. GL-free; the reference renderer
// uses it, and it is written independently of the GL path's Ψ code on purpose.
//
// In the normalised piece parameter u ∈ [0,1] with optical depths a = τ_front·L and
// b = τ_back·L, the optical depth reached at u is T(u) = a u + (b − a) u²/2 and
//   I = ∫₀¹ C(u) τ̂(u) e^{−T(u)} du,   τ̂(u) = a (1 − u) + b u,   α = 1 − e^{−(a+b)/2}.
// With C(u) = C_f (1 − u) + C_b u this is I = C_f·front + C_b·back, where
//   front = ∫₀¹ (1 − u) τ̂ e^{−T} du,   back = ∫₀¹ u τ̂ e^{−T} du,   front + back = α.
// Both weights are integrals of positive functions, which is how they are computed for
// optically thin pieces (Gauss–Legendre, no cancellation as a, b → 0). For thick pieces
// integration by parts gives front = 1 − Ψ and back = Ψ − e^{−(a+b)/2} with
// Ψ = ∫₀¹ e^{−T(u)} du, a Gaussian integral written through erfcx (τ increasing) or the
// Dawson function (τ decreasing); there neither difference cancels.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>

#include <glm/vec3.hpp>

namespace ptvr::reference {

// erfcx(x) = exp(x²)·erfc(x) for x ≥ 0, to ~1e-14 relative.
inline double erfcx(double x) {
  // Below 8 the rounding of x² costs at most 64 ulp in exp(x²).
  if (x < 8.0) return std::exp(x * x) * std::erfc(x);
  // Asymptotic series erfc(x) e^{x²} x √π = Σ (−1)^n (2n−1)!! / (2x²)^n; at x ≥ 8 the
  // twentieth term is below 1e-18.
  const double r = 1.0 / (2.0 * x * x);
  double term = 1.0, sum = 1.0;
  for (int n = 1; n <= 20; ++n) {
    term *= -(2.0 * n - 1.0) * r;
    sum += term;
  }
  return sum * std::numbers::inv_sqrtpi / x;
}

// Dawson's integral D(y) = e^{−y²} ∫₀^y e^{t²} dt for y ≥ 0, to ~1e-14 relative.
inline double dawson(double y) {
  if (y < 6.0) {
    // ∫₀^y e^{t²} dt = Σ y^{2n+1} / (n! (2n+1)): positive terms, no cancellation.
    const double y2 = y * y;
    double u = y, sum = y;
    for (int n = 1; n < 400; ++n) {
      u *= y2 / n;
      const double t = u / (2.0 * n + 1.0);
      sum += t;
      if (t < 1e-17 * sum && n > y2) break;
    }
    return std::exp(-y2) * sum;
  }
  // Asymptotic D(y) = 1/(2y) Σ (2n−1)!! / (2y²)^n, summed until the terms stop shrinking
  // (smallest term ≈ e^{−y²} < 3e-16 at y ≥ 6).
  const double r = 1.0 / (2.0 * y * y);
  double term = 1.0, sum = 1.0;
  for (int n = 1; n < 200; ++n) {
    const double next = term * (2.0 * n - 1.0) * r;
    if (next >= term || next < 1e-17) break;
    term = next;
    sum += term;
  }
  return sum / (2.0 * y);
}

// Gauss–Legendre nodes and weights on [0, 1], computed once by Newton's method, in T
// (the tests' high-precision references use long double).
template <int N, class T = double>
struct GaussLegendre01 {
  std::array<T, N> x{}, w{};
  GaussLegendre01() {
    // Newton stops once the step is below this (converged to T's precision).
    constexpr T stop = std::numeric_limits<T>::digits > 53 ? T(1e-19L) : T(1e-16);
    for (int i = 0; i < N; ++i) {
      T z = std::cos(std::numbers::pi_v<T> * (T(i) + T(0.75)) / (T(N) + T(0.5)));
      T dp = 1;
      for (int it = 0; it < 100; ++it) {
        T p0 = 1, p1 = z;  // Legendre recurrence for P_N(z) and its derivative
        for (int k = 2; k <= N; ++k) {
          const T p2 = ((T(2) * k - T(1)) * z * p1 - (T(k) - T(1)) * p0) / T(k);
          p0 = p1;
          p1 = p2;
        }
        dp = T(N) * (z * p1 - p0) / (z * z - T(1));
        const T dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < stop) break;
      }
      x[i] = T(0.5) * (T(1) - z);
      w[i] = T(1) / ((T(1) - z * z) * dp * dp);  // 2/((1−z²)P'²) halved for [0,1]
    }
  }
  static const GaussLegendre01& get() {
    static const GaussLegendre01 rule;
    return rule;
  }
};

// Ψ(a, b) = ∫₀¹ exp(−(a u + (b − a) u²/2)) du for a, b ≥ 0 through erfcx / Dawson.
// The closed forms cancel for thin pieces (ζ → 1), so there Ψ is a Gauss–Legendre sum of
// its positive integrand; the weights below use the closed form only where max(a, b) > 8.
inline double gaussianPsi(double a, double b) {
  const double m = std::max(a, b);
  if (m <= 8.0) {  // kQuadratureMaxDepth
    const auto& rule = GaussLegendre01<16>::get();
    double psi = 0;
    for (int i = 0; i < 16; ++i) psi += rule.w[i] * std::exp(-rule.x[i] * (a + 0.5 * (b - a) * rule.x[i]));
    return psi;
  }
  const double zeta = std::exp(-0.5 * (a + b));
  const double d = b - a;
  if (std::abs(d) <= 1e-12 * m) {  // homogeneous: Ψ = (1 − e^{−m'})/m', m' the mean
    const double mean = 0.5 * (a + b);
    return -std::expm1(-mean) / mean;
  }
  const double s = std::sqrt(0.5 * std::abs(d));
  if (d > 0) {
    // T(u) = (s(u + a/d))² − a²/(2d): Ψ = √π/(2s) [erfcx(a/2s) − ζ erfcx(b/2s)].
    return 0.5 / (s * std::numbers::inv_sqrtpi) *
           (erfcx(a / (2 * s)) - zeta * erfcx(b / (2 * s)));
  }
  // T(u) = a²/(2|d|) − (s(a/|d| − u))²: Ψ = [D(a/2s) − ζ D(b/2s)] / s.
  return (dawson(a / (2 * s)) - zeta * dawson(b / (2 * s))) / s;
}

struct SegmentWeights {
  double front = 0;  // weight of the front colour in I
  double back = 0;   // weight of the back colour in I
  double zeta = 1;   // transmittance e^{−(a+b)/2}
  double alpha = 0;  // 1 − zeta, without cancellation
};

// Thin/thick switch. Measured against adaptive Gauss–Kronrod over a grid of (a, b) from
// 0 to 1e6: 8 points for max(a, b) ≤ 1 and 16 points up to 8 stay within 2e-14 relative,
// the closed forms above 8 within 2e-15 (the requirement is 1e-7).
inline constexpr double kQuadratureMaxDepth = 8.0;

namespace detail {
template <int N>
inline void quadratureWeights(double a, double b, SegmentWeights& w) {
  const auto& rule = GaussLegendre01<N>::get();
  const double d = b - a;
  double front = 0, back = 0;
  for (int i = 0; i < N; ++i) {
    const double u = rule.x[i];
    const double tau = a + d * u;
    const double f = rule.w[i] * tau * std::exp(-u * (a + 0.5 * d * u));
    front += (1.0 - u) * f;
    back += u * f;
  }
  w.front = front;
  w.back = back;
}
}  // namespace detail

// Weights of one linear piece with optical depths a = τ_front·L, b = τ_back·L (≥ 0).
inline SegmentWeights segmentWeights(double a, double b) {
  SegmentWeights w;
  a = std::max(a, 0.0);
  b = std::max(b, 0.0);
  w.zeta = std::exp(-0.5 * (a + b));
  w.alpha = -std::expm1(-0.5 * (a + b));
  const double m = std::max(a, b);
  if (m == 0.0) return w;
  if (m <= 1.0) {
    detail::quadratureWeights<8>(a, b, w);
  } else if (m <= kQuadratureMaxDepth) {
    detail::quadratureWeights<16>(a, b, w);
  } else {
    const double psi = gaussianPsi(a, b);
    w.front = std::max(0.0, 1.0 - psi);
    w.back = std::max(0.0, psi - w.zeta);
  }
  return w;
}

// Premultiplied colour and opacity of one piece of length L on which τ goes linearly
// from tauFront to tauBack and the colour from cFront to cBack.
struct PieceResult {
  glm::dvec3 rgb{0.0};
  double alpha = 0;
  double transmittance = 1;
};

inline PieceResult integrateLinearPiece(double length, double tauFront, double tauBack,
                                        const glm::dvec3& cFront, const glm::dvec3& cBack) {
  const SegmentWeights w = segmentWeights(tauFront * length, tauBack * length);
  return {cFront * w.front + cBack * w.back, w.alpha, w.zeta};
}

}  // namespace ptvr::reference
