// The classic (s_front, s_back, length) pre-integration table against the exact segment
// integral (ppi::integrateSegment): texels exact at the samples, the trilinear lookup's
// error between them for a smooth and a narrow-peak transfer function, and the build time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "core/Error.h"
#include "integration/PreintegrationTable.h"
#include "integration/SegmentIntegration.h"
#include "io/TransferFunctionFile.h"

namespace ptvr::ppi {
namespace {

// Largest and RMS difference over the four premultiplied channels.
struct ErrorStats {
  double max = 0.0, rms = 0.0;
};

enum class LengthDistribution {
  Uniform,  // l uniform in [0, L]
  Short,    // l log-uniform in [1e-3·L, L]: most segments in a fine mesh are short
};

enum class Read {
  Lookup,     // one trilinear lookup per segment
  Integrate,  // split at the breakpoints, a lookup per piece (what hapt.frag does)
};

ErrorStats lookupError(const PreintegrationTable& table, const TransferFunction& tf, int samples,
                       LengthDistribution lengths, Read read = Read::Integrate, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> s(table.scalarMin(), table.scalarMax()), u(0.0, 1.0);
  ErrorStats e;
  double sum = 0.0;
  for (int i = 0; i < samples; ++i) {
    const double sf = s(rng), sb = s(rng);
    const double l = lengths == LengthDistribution::Uniform
                         ? u(rng) * table.maxLength()
                         : table.maxLength() * std::pow(10.0, -3.0 * u(rng));
    const SegmentColor exact = integrateSegment(tf, sf, sb, l);
    const SegmentColor got = read == Read::Lookup ? table.lookup(sf, sb, l) : table.integrate(sf, sb, l);
    for (int c = 0; c < 4; ++c) {
      const double d = c < 3 ? got.rgb[c] - exact.rgb[c] : got.alpha - exact.alpha;
      e.max = std::max(e.max, std::abs(d));
      sum += d * d;
    }
  }
  e.rms = std::sqrt(sum / (4.0 * samples));
  return e;
}

const char* axisName(LengthAxis a) {
  switch (a) {
    case LengthAxis::Linear: return "linear";
    case LengthAxis::Sqrt: return "sqrt";
    case LengthAxis::Log: return "log";
  }
  return "?";
}

TEST(PreintegrationTable, RejectsBadArguments) {
  const TransferFunction tf = loadTransferFunction("default");
  auto message = [&](double lo, double hi, double len, int n, int nl) {
    try {
      PreintegrationTable t(tf, lo, hi, len, {.scalarSamples = n, .lengthSamples = nl});
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(1, 1, 1, 8, 8).find("scalar range"), std::string::npos);
  EXPECT_NE(message(0, NAN, 1, 8, 8).find("scalar range"), std::string::npos);
  EXPECT_NE(message(0, 1, 0, 8, 8).find("maxLength"), std::string::npos);
  EXPECT_NE(message(0, 1, INFINITY, 8, 8).find("maxLength"), std::string::npos);
  EXPECT_NE(message(0, 1, 1, 1, 8).find("scalarSamples"), std::string::npos);
  EXPECT_NE(message(0, 1, 1, 8, 1).find("lengthSamples"), std::string::npos);
}

TEST(PreintegrationTable, TexelsAreTheExactSegmentIntegrals) {
  const TransferFunction tf = loadTransferFunction("peak");
  for (LengthAxis axis : {LengthAxis::Linear, LengthAxis::Sqrt, LengthAxis::Log}) {
    const PreintegrationTable t(tf, -0.1, 1.1, 3.0,
                                {.scalarSamples = 17, .lengthSamples = 9, .lengthAxis = axis});
    EXPECT_EQ(t.texels().size(), std::size_t(17 * 17 * 9));
    EXPECT_EQ(t.bytes(), t.texels().size() * 16);
    for (int j = 0; j < 9; ++j) {
      const double l = t.axisToLength(j / 8.0);
      EXPECT_NEAR(t.lengthToAxis(l), j / 8.0, 1e-12) << axisName(axis);
      for (int b = 0; b < 17; ++b)
        for (int f = 0; f < 17; ++f) {
          const double sf = t.scalarSample(f), sb = t.scalarSample(b);
          const SegmentColor exact = integrateSegment(tf, sf, sb, l);
          const glm::vec4 texel = t.at(f, b, j);
          ASSERT_NEAR(texel.a, exact.alpha, 1e-6) << f << " " << b << " " << j;
          for (int c = 0; c < 3; ++c) ASSERT_NEAR(texel[c], exact.rgb[c], 1e-6);
          // the lookup at a sample returns the texel
          const SegmentColor got = t.lookup(sf, sb, l);
          ASSERT_NEAR(got.alpha, texel.a, 1e-6);
        }
    }
    EXPECT_EQ(t.at(5, 9, 0), glm::vec4(0.f));  // length 0: transparent
    EXPECT_NEAR(t.axisToLength(1.0), 3.0, 1e-12);
  }
}

TEST(PreintegrationTable, FastBuildMatchesReferenceBuild) {
  // Same splitting, Ψ in float instead of double; steps (equal x) and ranges beyond the
  // nodes included.
  TransferFunction step({{0.2, glm::dvec3(1, 0, 0), 0.0}, {0.5, glm::dvec3(0, 1, 0), 3.0},
                         {0.5, glm::dvec3(0, 0, 1), 0.5}, {0.9, glm::dvec3(1, 1, 0), 0.0}});
  for (const TransferFunction& tf :
       {loadTransferFunction("default"), loadTransferFunction("peak"), step}) {
    for (double maxLength : {0.05, 30.0}) {
      PreintegrationTableConfig config{.scalarSamples = 33, .lengthSamples = 17};
      config.build = PreintegrationBuild::Reference;
      const PreintegrationTable ref(tf, -0.1, 1.1, maxLength, config);
      config.build = PreintegrationBuild::Fast;
      const PreintegrationTable fast(tf, -0.1, 1.1, maxLength, config);
      double worst = 0;
      for (std::size_t i = 0; i < ref.texels().size(); ++i)
        for (int c = 0; c < 4; ++c)
          worst = std::max(worst, double(std::abs(ref.texels()[i][c] - fast.texels()[i][c])));
      std::printf("fast vs reference build (%s, L %g): max texel difference %.2e\n",
                  tf.name.empty() ? "step" : tf.name.c_str(), maxLength, worst);
      EXPECT_LT(worst, 2e-6) << tf.name << " L " << maxLength;  // measured ≤ 3.6e-7
    }
  }
}

TEST(PreintegrationTable, ConstantTransferFunctionMatchesClosedForm) {
  // τ and C constant: α = 1 − exp(−τ·l), I = C·α, whatever the scalars; only the length
  // axis interpolates, so this isolates its error.
  const TransferFunction tf({{0.0, glm::dvec3(0.2, 0.5, 0.8), 2.0}, {1.0, glm::dvec3(0.2, 0.5, 0.8), 2.0}});
  const PreintegrationTable t(tf, 0.0, 1.0, 4.0, {.scalarSamples = 4, .lengthSamples = 64});
  EXPECT_DOUBLE_EQ(t.lengthScale(), 2.0);
  double worst = 0;
  for (double l = 0.0; l <= 4.0; l += 0.001) {
    const SegmentColor got = t.lookup(0.3, 0.7, l);
    const double alpha = -std::expm1(-2.0 * l);
    worst = std::max(worst, std::abs(got.alpha - alpha));
    EXPECT_NEAR(got.rgb.g, 0.5 * got.alpha, 1e-6);
  }
  std::printf("constant TF, tau*L = 8, 64 log-axis samples: max alpha error %.2e\n", worst);
  EXPECT_LT(worst, 2e-3);
  // clamped outside the table: lengths above L read the last slice, scalars the edge
  EXPECT_NEAR(t.lookup(0.5, 0.5, 100.0).alpha, -std::expm1(-8.0), 1e-6);
  EXPECT_NEAR(t.lookup(-5.0, 9.0, 1.0).alpha, -std::expm1(-2.0), 2e-3);
  EXPECT_EQ(t.lookup(NAN, 0.5, 1.0).alpha, t.lookup(0.0, 0.5, 1.0).alpha);
  EXPECT_EQ(t.lookup(0.5, 0.5, NAN).alpha, 0.0);
}

TEST(PreintegrationTable, ZeroOpacityMakesTheLogAxisLinear) {
  const TransferFunction tf({{0.0, glm::dvec3(1.0), 0.0}, {1.0, glm::dvec3(1.0), 0.0}});
  const PreintegrationTable t(tf, 0.0, 1.0, 2.0, {.scalarSamples = 2, .lengthSamples = 5});
  EXPECT_EQ(t.lengthScale(), 0.0);
  EXPECT_NEAR(t.lengthToAxis(0.5), 0.25, 1e-15);
  EXPECT_EQ(t.shaderAxes().w, 0.5f);
  for (const auto& texel : t.texels()) EXPECT_EQ(texel, glm::vec4(0.f));
}

// Lookup error against the exact integral over random (s_f, s_b, l), for the default preset
// (smooth: 4 colour pieces, opacity ramp 0..0.5) and the narrow peak (opacity 0 → 1 → 0
// over 0.55..0.65). L is chosen so that τ_max·L = 8: thick cells saturate. Tolerances are
// those measured at 128×128×64 with some margin; the printout is the error-vs-size table.
// The adapted scalar axis read as hapt.frag reads it (split at the breakpoints), and, for
// comparison, the uniform axis read with one lookup per segment (hapt before the adapted
// axis) and each change alone.
struct Case {
  const char* preset;
  double maxLength;
  int n, nl;
  LengthAxis axis;
  ScalarAxis scalar;
  Read read;
  double maxTol, rmsTol;  // uniform lengths
};

const char* readName(ScalarAxis a, Read r) {
  return a == ScalarAxis::Adapted ? (r == Read::Integrate ? "adapted, split" : "adapted, one lookup")
                                  : (r == Read::Integrate ? "uniform, split" : "uniform, one lookup");
}

TEST(PreintegrationTable, LookupErrorAgainstExactIntegral) {
  const Case cases[] = {
      // measured: max 2.1e-4, RMS 2.6e-5; max 1.0e-3, RMS 2.0e-5
      {"default", 16.0, 128, 64, LengthAxis::Log, ScalarAxis::Adapted, Read::Integrate, 4e-4, 4e-5},
      {"peak", 8.0, 128, 64, LengthAxis::Log, ScalarAxis::Adapted, Read::Integrate, 2e-3, 4e-5},
      // measured: max 2.3e-3, RMS 5.3e-5; max 3.1e-2, RMS 6.7e-4
      {"default", 16.0, 128, 64, LengthAxis::Log, ScalarAxis::Uniform, Read::Lookup, 4e-3, 1e-4},
      {"peak", 8.0, 128, 64, LengthAxis::Log, ScalarAxis::Uniform, Read::Lookup, 5e-2, 1.5e-3},
      // each change alone: max 2.6e-2 and 7.5e-2 on the peak
      {"peak", 8.0, 128, 64, LengthAxis::Log, ScalarAxis::Uniform, Read::Integrate, 5e-2, 1.5e-3},
      {"peak", 8.0, 128, 64, LengthAxis::Log, ScalarAxis::Adapted, Read::Lookup, 1.2e-1, 2e-3},
  };
  double adapted[2] = {0, 0}, uniform[2] = {0, 0};
  for (const Case& c : cases) {
    const TransferFunction tf = loadTransferFunction(c.preset);
    const PreintegrationTable t(tf, 0.0, 1.0, c.maxLength,
                                {.scalarSamples = c.n, .lengthSamples = c.nl, .lengthAxis = c.axis,
                                 .scalarAxis = c.scalar});
    const ErrorStats all = lookupError(t, tf, 20000, LengthDistribution::Uniform, c.read);
    const ErrorStats shortSegs = lookupError(t, tf, 20000, LengthDistribution::Short, c.read);
    std::printf("%-8s %3dx%3dx%2d %-6s %-19s build %.3f s: uniform l max %.2e rms %.2e | short l max "
                "%.2e rms %.2e\n", c.preset, c.n, c.n, c.nl, axisName(c.axis), readName(c.scalar, c.read),
                t.buildSeconds(), all.max, all.rms, shortSegs.max, shortSegs.rms);
    EXPECT_LT(all.max, c.maxTol) << c.preset << " " << readName(c.scalar, c.read);
    EXPECT_LT(all.rms, c.rmsTol) << c.preset << " " << readName(c.scalar, c.read);
    const int k = std::string(c.preset) == "peak";
    if (c.scalar == ScalarAxis::Adapted && c.read == Read::Integrate) adapted[k] = all.max;
    if (c.scalar == ScalarAxis::Uniform && c.read == Read::Lookup) uniform[k] = all.max;
  }
  // What the adapted axis is for: on the narrow peak, an order of magnitude.
  EXPECT_LT(adapted[1] * 10, uniform[1]);
  EXPECT_LT(adapted[0] * 4, uniform[0]);
}

// The adapted axis: every breakpoint inside the range is a knot on a sample of its own,
// read back exactly; the knots increase; a(s) is continuous and increasing; too many
// breakpoints for the samples (or the shader) fall back to the uniform axis.
TEST(PreintegrationTable, AdaptedAxisPutsEveryBreakpointOnASample) {
  const TransferFunction tf = loadTransferFunction("peak");
  const PreintegrationTable t(tf, 0.0, 1.0, 1.0, {.scalarSamples = 33, .lengthSamples = 4});
  ASSERT_EQ(t.scalarAxis(), ScalarAxis::Adapted);
  const auto& knots = t.knots();
  ASSERT_EQ(knots.size(), 5u);  // 0, 0.55, 0.6, 0.65, 1
  EXPECT_EQ(knots.front(), glm::dvec2(0.0, 0.0));
  EXPECT_EQ(knots.back(), glm::dvec2(1.0, 1.0));
  for (std::size_t k = 0; k < knots.size(); ++k) {
    const double i = knots[k].y * 32;
    EXPECT_EQ(i, std::round(i)) << "knot " << k << " between samples";
    EXPECT_EQ(t.scalarSample(int(std::round(i))), knots[k].x) << "knot " << k;
    EXPECT_EQ(t.scalarToAxis(knots[k].x), knots[k].y) << "knot " << k;
    if (k > 0) EXPECT_GT(knots[k].y, knots[k - 1].y);
  }
  // The peak's two pieces (0.1 of the range) hold more than half of the samples.
  EXPECT_GT(knots[3].y - knots[1].y, 0.5);
  for (int i = 1; i < 33; ++i) EXPECT_GT(t.scalarSample(i), t.scalarSample(i - 1));
  double previous = -1;
  for (double s = -0.5; s <= 1.5; s += 1e-3) {
    const double a = t.scalarToAxis(s);
    EXPECT_GE(a, previous);
    EXPECT_NEAR(a, previous < 0 ? a : previous, 0.05) << "a jump at " << s;
    previous = a;
  }
  EXPECT_EQ(t.scalarToAxis(std::nan("")), 0.0);
  // integrate() with a NaN end reads one texel (no pieces to split), as lookup() does.
  const SegmentColor nan = t.integrate(std::nan(""), 0.6, 0.5);
  EXPECT_EQ(nan.alpha, t.lookup(std::nan(""), 0.6, 0.5).alpha);
  // The shader's slots: padded with the last knot; too few slots is an error.
  const std::vector<glm::vec2> slots = t.shaderKnots(PreintegrationTable::shaderKnotSlots(5));
  ASSERT_EQ(slots.size(), 7u);
  EXPECT_EQ(slots[4], glm::vec2(1.f, 1.f));
  EXPECT_EQ(slots[6], glm::vec2(1.f, 1.f));
  EXPECT_THROW((void)t.shaderKnots(4), Error);
  // More intervals than samples: the uniform axis.
  const PreintegrationTable few(tf, 0.0, 1.0, 1.0, {.scalarSamples = 4, .lengthSamples = 4});
  EXPECT_EQ(few.scalarAxis(), ScalarAxis::Uniform);
  EXPECT_EQ(few.knots().size(), 2u);
  EXPECT_DOUBLE_EQ(few.scalarSample(1), 1.0 / 3.0);
  // Breakpoints outside the range do not count; a range inside one piece is uniform.
  const PreintegrationTable inside(tf, 0.56, 0.59, 1.0, {.scalarSamples = 16, .lengthSamples = 4});
  EXPECT_EQ(inside.knots().size(), 2u);
}

// The error-vs-size sweep and build timings behind the figures in the report. Several
// seconds: run with PTVR_PREINT_SWEEP=1.
TEST(PreintegrationTable, ErrorVersusSizeSweep) {
  if (!std::getenv("PTVR_PREINT_SWEEP")) GTEST_SKIP() << "set PTVR_PREINT_SWEEP=1";
  struct Size {
    int n, nl;
  };
  for (const char* preset : {"default", "peak"}) {
    const TransferFunction tf = loadTransferFunction(preset);
    const double tauMax = std::string(preset) == "peak" ? 1.0 : 0.5;
    for (double depth : {0.1, 8.0}) {
      for (Size s : {Size{32, 16}, Size{64, 32}, Size{128, 32}, Size{128, 64}, Size{256, 64}})
        for (LengthAxis axis : {LengthAxis::Linear, LengthAxis::Sqrt, LengthAxis::Log}) {
          const PreintegrationTable t(tf, 0.0, 1.0, depth / tauMax,
                                      {.scalarSamples = s.n, .lengthSamples = s.nl, .lengthAxis = axis});
          const ErrorStats uniform = lookupError(t, tf, 20000, LengthDistribution::Uniform);
          const ErrorStats shortSegs = lookupError(t, tf, 20000, LengthDistribution::Short);
          std::printf("%-8s tau*L=%-4g %3dx%3dx%2d %-6s build %.3f s: uniform l max %.2e rms %.2e "
                      "| short l max %.2e rms %.2e\n", preset, depth, s.n, s.n, s.nl,
                      axisName(axis), t.buildSeconds(), uniform.max, uniform.rms, shortSegs.max,
                      shortSegs.rms);
        }
    }
  }
  for (const char* preset : {"default", "peak"})
    for (PreintegrationBuild build : {PreintegrationBuild::Fast, PreintegrationBuild::Reference})
      for (int threads : {1, 2}) {
        PreintegrationTableConfig config{.threads = threads};
        config.build = build;
        const PreintegrationTable t(loadTransferFunction(preset), 0.0, 1.0, 8.0, config);
        std::printf("build 128x128x64 %s, %s, %d thread(s): %.3f s\n", preset,
                    build == PreintegrationBuild::Fast ? "fast" : "reference", threads,
                    t.buildSeconds());
      }
}

}  // namespace
}  // namespace ptvr::ppi
