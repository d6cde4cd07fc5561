// Accumulation precision (issue 7): 10⁴ thin, nearly transparent cells along every ray,
// through the HAPT renderer (its RGBA32F framebuffer) against the reference and the closed
// form; and the same back-to-front `over` chain blended straight into an RGBA16F and an
// RGBA32F FloatFramebuffer, against the double-precision composite, to pick the format.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "../gl/GLTestFixture.h"
#include "gl/FloatFramebuffer.h"
#include "gl/Handles.h"
#include "gl/Program.h"
#include "hapt/HaptParams.h"
#include "hapt/HaptRenderer.h"
#include "image/ImageCompare.h"
#include "reference/ReferenceRenderer.h"
#include "sort/testing/SyntheticMeshes.h"

namespace ptvr::stability {
namespace {

class AccumulationGLTest : public BackendGLTest {};
// The 10⁴-slab column through the renderers costs seconds: the default backend only (the
// other is the same llvmpipe).
class AccumulationRenderGLTest : public AccumulationGLTest {};

// The over chain: dst = src + (1 − src.a)·dst, `layers` times, with one premultiplied
// layer colour; returns the largest |error| of any channel against the double composite.
double blendChain(FloatFormat format, int layers, double alpha, glm::dvec3 colour) {
  FloatFramebuffer fbo(8, 8, format);
  fbo.bind();
  fbo.clear(glm::vec4(0.f));
  Program p = Program::build({.vertex = "test_fill.vert", .fragment = "test_fill.frag"});
  p.use();
  const glm::vec4 layer(glm::vec3(colour * alpha), float(alpha));
  glUniform4f(p.uniform("uColor"), layer.r, layer.g, layer.b, layer.a);
  GLVertexArray vao = GLVertexArray::create();
  glBindVertexArray(vao.id());
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  for (int i = 0; i < layers; ++i) glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_BLEND);
  const ImageRGBA img = fbo.readback();
  // exact: α_total = 1 − (1 − α)^n, rgb = C·α_total (constant colour), from the float layer
  const double a = double(layer.a);
  const double total = -std::expm1(double(layers) * std::log1p(-a));
  double worst = 0;
  for (int c = 0; c < 4; ++c) {
    const double want = c < 3 ? double(layer[c]) / a * total : total;
    worst = std::max(worst, std::abs(double(img.at(3, 3)[c]) - want));
  }
  return worst;
}

TEST_P(AccumulationGLTest, Rgba16fAgainstRgba32f) {
  const glm::dvec3 colour(1.0, 0.5, 0.25);
  struct Case {
    int layers;
    double alpha;
  };
  for (const Case c : {Case{10000, 1e-4}, Case{10000, 1e-5}, Case{1000, 1e-3}, Case{100, 1e-2}}) {
    const double e32 = blendChain(FloatFormat::RGBA32F, c.layers, c.alpha, colour);
    const double e16 = blendChain(FloatFormat::RGBA16F, c.layers, c.alpha, colour);
    const double total = -std::expm1(c.layers * std::log1p(-c.alpha));
    std::printf("ACCUM blend %s | %5d layers of alpha %.0e (total alpha %.4f) | max |error| RGBA32F "
                "%.2e, RGBA16F %.2e\n", GetParam().c_str(), c.layers, c.alpha, total, e32, e16);
    // 32-bit float: n roundings of relative 6e-8 each, ≤ n·6e-8 in the worst case
    EXPECT_LE(e32, c.layers * 6e-8) << c.layers << " layers of " << c.alpha;
  }
}

TEST_P(AccumulationRenderGLTest, TenThousandThinCellsMatchReference) {
  // A 1 × 1 × 10⁴ column of Kuhn cubes (6·10⁴ cells), seen end-on in parallel projection:
  // every ray crosses 10⁴ slabs, each of optical depth 1e-4 (2–3 cells per slab).
  const int n = 10000;
  const double tau = 1e-4;
  TetMesh column = ptvr::testing::kuhnGrid(1, 1, n, 1.0);
  const glm::dvec3 colour(1.0, 0.5, 0.25);
  Scene s;
  s.mesh = &column;
  s.tf = TransferFunction({{-1e9, colour, tau}, {1e9, colour, tau}});
  s.camera.position = glm::dvec3(0.5, 0.5, 2.0 * n);  // near = 1e-3·far stays above the column
  s.camera.focalPoint = glm::dvec3(0.5, 0.5, n / 2.0);
  s.camera.viewUp = glm::dvec3(0, 1, 0);
  s.camera.parallel = true;
  s.camera.parallelScale = 0.45;  // every pixel centre inside the column
  s.camera.resetClippingRange(column.bounds());
  s.width = s.height = 12;
  FrameStats stats;
  const ImageRGBA ref = ReferenceRenderer().render(s, stats);
  const double alpha = -std::expm1(-tau * n);
  auto worstVsExact = [&](const ImageRGBA& img) {
    double w = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        for (int c = 0; c < 4; ++c)
          w = std::max(w, std::abs(double(img.at(x, y)[c]) - (c < 3 ? colour[c] * alpha : alpha)));
    return w;
  };
  const double refErr = worstVsExact(ref);
  std::string counters;
  for (const auto& [name, value] : stats.counters) counters += " " + name + "=" + std::to_string(value);
  std::printf("ACCUM column %s | 1e4 slabs, total alpha %.6f | reference vs exact max %.2e (centre "
              "alpha %.7f) |%s\n", GetParam().c_str(), alpha, refErr, ref.at(6, 6)[3], counters.c_str());
  EXPECT_LE(refErr, 1e-6);
  context.reset();
  for (HaptInterpolation interp : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
    HaptRenderer r({.backend = GetParam(), .interpolation = interp});
    const ImageRGBA img = r.render(s, stats);
    const double e = worstVsExact(img);
    const ImageDiff d = compareImages(img, ref);
    std::printf("ACCUM column %s | HAPT %s RGBA32F: vs exact max %.2e, vs reference max %.2e rmse %.2e\n",
                GetParam().c_str(), valueName(interp).data(), e, d.maxAbs, d.rmse);
    // 6·10⁴ cells, each rounding the blend once (6e-8 relative) and its own segment
    EXPECT_LE(e, 2e-3) << "HAPT over 1e4 slabs drifts from the closed form";
  }
}

PTVR_INSTANTIATE_BACKENDS(AccumulationGLTest);

INSTANTIATE_TEST_SUITE_P(Backends, AccumulationRenderGLTest, ::testing::Values(headlessBackends().front()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace ptvr::stability
