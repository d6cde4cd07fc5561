#pragma once
// Partial pre-integration (Moreland & Angel, "A Fast High Accuracy Volume Renderer for
// Unstructured Data", VolVis 2004): the colour and opacity of a ray segment along which
// the attenuation τ and the colour C both vary linearly.
//
// With a = τ_front·D and b = τ_back·D (D the segment length, "front" the end nearer the
// eye), the optical depth from the front to the fraction u of the segment is
// a·u + (b − a)·u²/2, and
//   ζ      = exp(−(a + b)/2)                               (transparency of the segment)
//   Ψ(a,b) = ∫₀¹ exp(−(a·u + (b − a)·u²/2)) du             (M&A eq. 7)
//   I      = C_f·(1 − Ψ) + C_b·(Ψ − ζ),   α = 1 − ζ       (premultiplied, M&A eq. 8)
// Ψ depends on a and b only, never on the transfer function. Always ζ ≤ Ψ ≤ 1.
//
// Closed forms (derived by completing the square; d = b − a, c = (a + b)/2):
//   d > 0:  Ψ = √(π/(2d))·[erfcx(a/√(2d)) − ζ·erfcx(b/√(2d))]
//   d < 0:  Ψ = √(2/|d|)·[F(a/√(2|d|)) − ζ·F(b/√(2|d|))]      (F = Dawson's integral)
//   d = 0:  Ψ = −expm1(−c)/c
// Written with the scaled functions erfcx and F, neither term over- or underflows and the
// bracket only cancels when ζ ≈ 1, i.e. when a and b are both small; there the Taylor
// series Ψ = Σₙ (−1)ⁿ/n! ∫₀¹ (a·u + (d/2)·u²)ⁿ du is used instead (its first terms are
// 1 − a/3 − b/6 + a²/15 + 3ab/40 + b²/40).
//
// Two implementations: `psi` (double, the accurate one, for tables and references) and
// `psiFloat` (float, operation for operation the same as shaders/hapt_psi.glsl).
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace ptvr::ppi {

// --- special functions, x ≥ 0 (negative arguments are treated as 0) --------------------
// erfcx(x) = exp(x²)·erfc(x); relative error ~1e-14 (uses std::erfc below x = 26).
double erfcx(double x);
// Dawson's integral F(x) = exp(−x²)·∫₀ˣ exp(t²) dt; relative error ~1e-14.
double dawson(double x);
// Float versions with the operations of the GLSL: erfcx through the Chebyshev fit of
// Numerical Recipes' erfcc (t·exp(poly(t)), t = 1/(1 + x/2), relative error < 1.2e-7);
// Dawson through Rybicki's sampling theorem (h = 0.4, six pairs of terms), a series for
// small x and the asymptotic series for large x (relative error ~3e-7).
float erfcxFloat(float x);
float dawsonFloat(float x);

// --- Ψ ------------------------------------------------------------------------------------
// Ψ(a, b) for a, b ≥ 0 (front and back optical depths of the segment). NaN or negative
// inputs count as 0, +∞ and values above 1e300 as 1e300; the result is finite and clamped
// into [ζ, 1]. Relative error ≤ 1e-12 over the tested range (tests/hapt), measured
// ≤ 5.1e-14 from 0 to 1e300 (tests/stability/PsiStabilityTest.cpp).
double psi(double a, double b);
// Same in float, mirroring shaders/hapt_psi.glsl; inputs capped at 1e37 (so Ψ ≥ 1e-37
// stays normal); relative error ≤ 1e-5 (tested), measured ≤ 1.6e-6 up to the cap.
float psiFloat(float a, float b);

// 1 − exp(−c) in float without cancellation (series below 0.1), as haptOneMinusExp.
float oneMinusExpFloat(float c);
// The weights of a segment in float, as shaders/hapt_psi.glsl's haptSegmentWeights (and so
// haptLinearSegment) computes them: I = C_f·oneMinusPsi + C_b·psiMinusZeta, α = alpha.
// Each is accurate relative to its own size, also for tiny a and b (measured ≤ 3e-6,
// tests/stability): 1 − Ψ and Ψ − ζ from the series without its constant term, α from
// oneMinusExpFloat, never as differences of numbers near 1.
struct SegmentWeightsFloat {
  float oneMinusPsi, psiMinusZeta, alpha;
};
SegmentWeightsFloat segmentWeightsFloat(float a, float b);

// The premultiplied colour and opacity of one linear segment.
struct SegmentColor {
  glm::dvec3 rgb{0.0};
  double alpha = 0.0;
};
// tauFront, tauBack: attenuation per unit length at the two ends; length ≥ 0;
// colourFront/Back: the (non-premultiplied) emission colour at the ends.
SegmentColor integrateLinearSegment(const glm::dvec3& colourFront, const glm::dvec3& colourBack,
                                    double tauFront, double tauBack, double length);

// --- the tabulated form -----------------------------------------------------------------
// Ψ sampled on an n×n grid over γ = x/(1 + x), which maps x ∈ [0, ∞) onto [0, 1): sample
// (i, j) holds Ψ(a_i, b_j) with γ(a_i) = i/(n − 1), γ(b_j) = j/(n − 1); the last row and
// column (γ = 1, x = ∞) hold the limit Ψ = 0.
//
// Axis convention (the one public code gets wrong): the FRONT optical depth a runs along
// the fast axis i (texture s / x), the BACK optical depth b along the slow axis j
// (texture t / y). values[j·n + i] = Ψ(a_i, b_j). As a GL texture of n×n texels, Ψ(a, b)
// is at s = (γ(a)·(n − 1) + 0.5)/n, t = (γ(b)·(n − 1) + 0.5)/n with linear filtering.
class PsiTable {
public:
  explicit PsiTable(int n = 512);
  int size() const { return n_; }
  const std::vector<float>& values() const { return values_; }
  float at(int i, int j) const { return values_[std::size_t(j) * std::size_t(n_) + std::size_t(i)]; }
  // Bilinear interpolation in (γ(a), γ(b)), clamped into [ζ, 1] (quantisation otherwise
  // yields Ψ < ζ and so negative colour).
  double lookup(double a, double b) const;

private:
  int n_;
  std::vector<float> values_;
};

}  // namespace ptvr::ppi
