#pragma once
// A classic pre-integration table over (s_front, s_back, length) for one transfer
// function (Röttger, Kraus & Ertl, "Hardware-Accelerated Volume and Isosurface Rendering
// Based on Cell-Projection", Vis 2000; Engel, Kraus & Ertl, "High-Quality Pre-Integrated
// Volume Rendering Using Hardware-Accelerated Pixel Shading", 2001): each texel holds the
// exact premultiplied colour and opacity of the segment whose scalar runs linearly from
// s_front to s_back over `length` world units, integrated as ppi::integrateSegment does
// (split at every breakpoint, partial pre-integration per piece: exact for a
// piecewise-linear transfer function; see PreintegrationBuild). The fragment stage then
// needs one trilinear fetch instead of the loop over breakpoints; the price is a table
// rebuilt on every transfer-function change and the interpolation error between texels,
// which grows with the sharpness of the transfer function in texels
// (tests/integration/PreintegrationTableTest.cpp: at 128×128×64 and τ_max·L = 8, max
// 2.3e-3 / RMS 5e-5 for the "default" preset, max 3.1e-2 / RMS 6.7e-4 for "peak", whose
// 0.1-wide opacity peak spans 13 scalar samples).
//
// The incremental build (Engel et al. 2001; Lum, Wilson & Ma 2004: an entry composed from
// a shorter one and one scalar step) is not used: with length as the third axis, the
// shorter segment's length l·(m − 1)/m falls between length samples, so each step adds
// an interpolation error that accumulates over m steps, and the direct build reusing each
// (s_front, s_back) pair's pieces over all lengths is already ~0.1–0.2 s (one core).
//
// Stored as float RGBA (16 bytes a texel, 16 MiB at 128×128×64): upload as RGBA32F, which
// keeps the GLSL within 1.6e-6 of lookup() (RGBA16F halves the memory but adds up to
// 4.9e-4, a third of the default preset's interpolation error; PreintegrationTableGLTest).
//
// Axes and texel layout (the GLSL mirror is shaders/hapt_preint_table.glsl):
//   x (fast) = s_front, y = s_back: node-centred samples s_i at axis values a = i/(n − 1)
//     through the scalar axis a(s) (ScalarAxis below);
//   z (slow) = length, through the length axis u(l) ∈ [0, 1], sample j at u = j/(nl − 1).
//   texels()[(j·n + iBack)·n + iFront]. As a GL 3D texture of n×n×nl texels with linear
//   filtering, the texel coordinate of axis value v ∈ [0, 1] is (v·(size − 1) + 0.5)/size.
// Scalars outside [smin, smax] and lengths above maxLength are clamped onto the table:
// pick the scalar range of the data (not the transfer function's: clamping s_front or
// s_back changes the segment) and maxLength ≥ the longest segment (a tet's longest edge
// bounds every segment through it).
//
// Length axis (LengthAxis::Log, the default): u = log1p(k·l) / log1p(k·L) with
// k = τ_max (the largest attenuation of the transfer function) and L = maxLength. Short
// segments (k·l ≪ 1), the great majority in a fine mesh, get evenly spaced samples where
// colour and opacity grow linearly with l; where the optical depth k·l passes 1 and the
// opacity saturates, the spacing grows geometrically and the samples follow exp(−k·l).
// Linear spacing wastes samples on the saturated end; sqrt spacing is dense near 0 but
// bends even the linear part. The three are measured against each other in the tests.
//
// Scalar axis (ScalarAxis::Adapted, the default): a(s) is piecewise linear through knots
// (s, a): smin, every breakpoint of the transfer function inside (smin, smax), smax; each
// knot falls on a sample (its a is a whole number of samples). The table's value is smooth
// in s_front and s_back between breakpoints and has a kink at each, so with the kinks on
// sample lines the bilinear interpolation never straddles one, and a segment that starts
// or ends at a breakpoint reads exact texels along that axis. The samples are shared among
// the knots' intervals by thirds: by scalar extent, by opacity change and by colour change
// where it is visible (at least one sample each), so a narrow peak gets the samples it
// needs. Read through integrate() (split at the breakpoints, as hapt.frag does), at
// 128×128×64 and τ_max·L = 8 (tests/integration/PreintegrationTableTest.cpp): "peak" max
// 1.0e-3 / RMS 2.0e-5 against 3.1e-2 / 6.7e-4 for one lookup on the uniform axis,
// "default" 2.1e-4 / 2.6e-5 against 2.3e-3 / 5.3e-5. Either change alone gains little: the
// split on the uniform axis still straddles kinks (2.6e-2), one lookup on the adapted axis
// still reads across them (7.5e-2).
// ScalarAxis::Uniform: s_i = smin + i·(smax − smin)/(n − 1), knots smin and smax only.
#include <cstddef>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "core/TransferFunction.h"
#include "integration/PartialPreintegration.h"

namespace ptvr::ppi {

enum class LengthAxis {
  Linear,  // u = l / L
  Sqrt,    // u = √(l / L)
  Log,     // u = log1p(k·l) / log1p(k·L), k = τ_max (linear when τ_max·L → 0)
};

enum class ScalarAxis {
  Uniform,  // s_i = smin + i·(smax − smin)/(n − 1)
  Adapted,  // piecewise linear with every breakpoint on a sample (see above)
};

// How the texels are integrated. Both split at every breakpoint and use partial
// pre-integration per piece; they differ in arithmetic only.
enum class PreintegrationBuild {
  // ppi::integrateSegment per texel, Ψ in double (ppi::psi): the definition; 10–20×
  // slower (128×128×64: ~2 s against 0.1–0.2 s on one core here).
  Reference,
  // Per (s_front, s_back) the pieces and their end values once, then every length with
  // Ψ in float (ppi::psiFloat, relative error ≤ 1e-5), skipping pieces with zero
  // attenuation and stopping once the segment is opaque (1 − α < 1e-7). Texels within
  // 3.6e-7 of Reference (measured; 2e-6 tested), far below the interpolation error.
  Fast,
};

struct PreintegrationTableConfig {
  int scalarSamples = 128;  // n: samples along s_front and along s_back (≥ 2)
  int lengthSamples = 64;   // nl: samples along the length axis (≥ 2)
  LengthAxis lengthAxis = LengthAxis::Log;
  ScalarAxis scalarAxis = ScalarAxis::Adapted;
  int threads = 0;          // OpenMP threads for the build; 0: OpenMP's default
  PreintegrationBuild build = PreintegrationBuild::Fast;
};

class PreintegrationTable {
public:
  // Builds the table. Throws Error naming the argument for smin ≥ smax, a non-finite
  // range, maxLength ≤ 0 or non-finite, or fewer than 2 samples on an axis.
  PreintegrationTable(const TransferFunction& tf, double smin, double smax, double maxLength,
                      PreintegrationTableConfig config = {});

  int scalarSamples() const { return n_; }
  int lengthSamples() const { return nl_; }
  double scalarMin() const { return smin_; }
  double scalarMax() const { return smax_; }
  double maxLength() const { return maxLength_; }
  LengthAxis lengthAxis() const { return axis_; }
  // k of LengthAxis::Log (τ_max of the transfer function; 0 for the other axes).
  double lengthScale() const { return k_; }
  // Wall time the constructor spent integrating (seconds).
  double buildSeconds() const { return buildSeconds_; }

  // Premultiplied (r, g, b, α), texels()[(j·n + iBack)·n + iFront]; 16 bytes a texel.
  const std::vector<glm::vec4>& texels() const { return texels_; }
  const glm::vec4& at(int iFront, int iBack, int iLength) const {
    return texels_[(std::size_t(iLength) * std::size_t(n_) + std::size_t(iBack)) * std::size_t(n_) +
                   std::size_t(iFront)];
  }
  std::size_t bytes() const { return texels_.size() * sizeof(glm::vec4); }

  // The length axis: u(l) ∈ [0, 1] (clamped) and its inverse.
  double lengthToAxis(double length) const;
  double axisToLength(double u) const;
  // The four numbers the GLSL takes as the uniform uPreintAxes:
  // (smin, 1/(smax − smin), k or 0, 1/log1p(k·L) for Log, 1/L for Linear and Sqrt), with
  // the axis picked by the define HAPT_PREINT_AXIS (0 linear, 1 sqrt, 2 log). The GLSL
  // reads the scalar axis from shaderKnots(); x and y say the range for other readers.
  glm::vec4 shaderAxes() const;

  // The scalar axis: a(s) ∈ [0, 1] (clamped; NaN: 0), sample i's scalar, and the knots
  // (s, a) in increasing s, the first (smin, 0) and the last (smax, 1). Adapted falls back
  // to Uniform's two knots when the breakpoints inside the range outnumber
  // kMaxInteriorKnots or the samples (n − 1 intervals, one at least per knot interval).
  ScalarAxis scalarAxis() const { return scalarAxis_; }
  double scalarToAxis(double s) const;
  double scalarSample(int i) const { return samples_[std::size_t(i)]; }
  const std::vector<glm::dvec2>& knots() const { return knots_; }
  static constexpr int kMaxInteriorKnots = 62;
  // The knot slots of the GLSL (HAPT_PREINT_KNOTS) for a transfer function of
  // `nodeCount` nodes: min(nodeCount, kMaxInteriorKnots) + 2.
  static int shaderKnotSlots(int nodeCount);
  // The knots as the uniform uPreintKnots takes them: `slots` of them (≥ knots().size()),
  // the last knot repeated into the unused ones. Throws Error when there are fewer slots.
  std::vector<glm::vec2> shaderKnots(int slots) const;

  // Trilinear interpolation between texel centres, every axis clamped; the CPU mirror of
  // haptPreintTable() (without the GPU's reduced filter-weight precision).
  SegmentColor lookup(double sFront, double sBack, double length) const;
  // The segment as hapt.frag integrates it with the table: split at every breakpoint of
  // the transfer function (as integrateSegment splits it), each piece looked up over its
  // share of the length, composited front to back. A piece never crosses a breakpoint, so
  // with the adapted axis its bilinear cell never straddles the table's kinks.
  SegmentColor integrate(double sFront, double sBack, double length) const;

private:
  int n_, nl_;
  double smin_, smax_, maxLength_;
  LengthAxis axis_;
  ScalarAxis scalarAxis_;
  std::vector<glm::dvec2> knots_;
  std::vector<double> samples_;
  std::vector<double> breakpoints_;  // the transfer function's distinct node x, increasing
  double k_ = 0.0;
  double buildSeconds_ = 0.0;
  std::vector<glm::vec4> texels_;
};

}  // namespace ptvr::ppi
