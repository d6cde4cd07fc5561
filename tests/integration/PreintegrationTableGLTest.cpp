// shaders/hapt_preint_table.glsl against PreintegrationTable::lookup: the table uploaded as
// an RGBA32F (and RGBA16F) 3D texture, haptPreintTable() run on a table of (s_f, s_b, l)
// inputs by a vertex shader written here (one input per point, rasterisation off, results
// to an SSBO), compared with the C++ trilinear lookup and with the exact integral.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "../gl/GLTestFixture.h"
#include "../gl/VertexKernel.h"
#include "gl/Bindings.h"
#include "gl/Handles.h"
#include "gl/Program.h"
#include "integration/PreintegrationTable.h"
#include "integration/SegmentIntegration.h"
#include "io/TransferFunctionFile.h"

namespace ptvr {
namespace {

// Test-only vertex shader: it borrows the scratch (input) and keys (output) bindings.
constexpr const char* kTestShaderName = "preint_table_test.vert";
constexpr const char* kTestShader = R"(#version 450 core
#include "bindings.glsl"
#include "hapt_preint_table.glsl"
layout(std430, binding = PTVR_BINDING_SSBO_SCRATCH) readonly buffer Inputs { vec4 segment[]; };
layout(std430, binding = PTVR_BINDING_SSBO_KEYS) writeonly buffer Outputs { vec4 result[]; };
void main() {
  vec4 v = segment[gl_VertexID];
  result[gl_VertexID] = haptPreintTable(v.x, v.y, v.z);
  gl_Position = vec4(0.0);
}
)";

const char* axisDefine(ppi::LengthAxis axis) {
  switch (axis) {
    case ppi::LengthAxis::Linear: return "HAPT_PREINT_AXIS 0";
    case ppi::LengthAxis::Sqrt: return "HAPT_PREINT_AXIS 1";
    case ppi::LengthAxis::Log: return "HAPT_PREINT_AXIS 2";
  }
  return "";
}

Program buildTestProgram(ppi::LengthAxis axis, int nodeCount) {
  return Program::build({.vertex = kTestShaderName,
                         .defines = {axisDefine(axis), "HAPT_NODE_COUNT " + std::to_string(nodeCount)},
                         .reader = test::inlineShaderReader(kTestShaderName, kTestShader)});
}

// The table as the renderer would upload it: one level, linear filtering, clamp to edge.
GLTexture uploadTable(const ppi::PreintegrationTable& t, GLenum internalFormat) {
  GLTexture tex = GLTexture::create(GL_TEXTURE_3D);
  const int n = t.scalarSamples(), nl = t.lengthSamples();
  glTextureStorage3D(tex.id(), 1, internalFormat, n, n, nl);
  glTextureSubImage3D(tex.id(), 0, 0, 0, 0, n, n, nl, GL_RGBA, GL_FLOAT, t.texels().data());
  glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTextureParameteri(tex.id(), wrap, GL_CLAMP_TO_EDGE);
  return tex;
}

class PreintegrationTableGLTest : public BackendGLTest {
protected:
  // `nodeCount`: the transfer function's, as HAPT_NODE_COUNT is in the renderer.
  std::vector<glm::vec4> run(const ppi::PreintegrationTable& t, int nodeCount, GLenum internalFormat,
                             const std::vector<glm::vec4>& inputs) {
    Program program = buildTestProgram(t.lengthAxis(), nodeCount);
    program.use();
    const glm::vec4 axes = t.shaderAxes();
    glProgramUniform4f(program.id(), program.uniform("uPreintAxes"), axes.x, axes.y, axes.z,
                       axes.w);
    const int slots = ppi::PreintegrationTable::shaderKnotSlots(nodeCount);
    const std::vector<glm::vec2> knots = t.shaderKnots(slots);
    glProgramUniform2fv(program.id(), program.uniform("uPreintKnots"), slots, &knots[0].x);
    GLTexture tex = uploadTable(t, internalFormat);
    glBindTextureUnit(binding::texPreint, tex.id());
    return test::runVertexKernel(inputs, inputs.size());
  }
};

// Inputs: every texel centre of a coarse sub-grid, random points in and beyond the range,
// very short and over-long segments.
std::vector<glm::vec4> makeInputs(const ppi::PreintegrationTable& t) {
  std::vector<glm::vec4> in;
  const double lo = t.scalarMin(), hi = t.scalarMax();
  const int n = t.scalarSamples(), nl = t.lengthSamples();
  for (int j = 0; j < nl; j += 3)
    for (int b = 0; b < n; b += 5)
      for (int f = 0; f < n; f += 5)
        in.emplace_back(float(t.scalarSample(f)), float(t.scalarSample(b)),
                        float(t.axisToLength(double(j) / (nl - 1))), 0.f);
  // every knot (a breakpoint: the adapted axis puts it on a sample) against every other
  for (const glm::dvec2& kf : t.knots())
    for (const glm::dvec2& kb : t.knots()) in.emplace_back(float(kf.x), float(kb.x), float(0.3 * t.maxLength()), 0.f);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> s(lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo)),
      u(0.0, 1.0);
  for (int i = 0; i < 4000; ++i) {
    const double l = i % 4 == 0 ? t.maxLength() * std::pow(10.0, -4.0 * u(rng))
                                : u(rng) * 1.1 * t.maxLength();
    in.emplace_back(float(s(rng)), float(s(rng)), float(l), 0.f);
  }
  in.emplace_back(float(lo), float(hi), 0.f, 0.f);
  in.emplace_back(float(hi), float(lo), 1e-7f, 0.f);
  return in;
}

TEST_P(PreintegrationTableGLTest, GlslMatchesCppLookup) {
  for (const char* preset : {"default", "peak"}) {
    const TransferFunction tf = loadTransferFunction(preset);
    for (ppi::LengthAxis axis : {ppi::LengthAxis::Log, ppi::LengthAxis::Sqrt, ppi::LengthAxis::Linear}) {
      const ppi::PreintegrationTable t(tf, 0.0, 1.0, 8.0,
                                       {.scalarSamples = 64, .lengthSamples = 32, .lengthAxis = axis});
      const std::vector<glm::vec4> in = makeInputs(t);
      for (GLenum format : {GLenum(GL_RGBA32F), GLenum(GL_RGBA16F)}) {
        const std::vector<glm::vec4> r = run(t, int(tf.nodes().size()), format, in);
        double worstVsCpp = 0, worstVsExact = 0, worstCppVsExact = 0;
        for (std::size_t i = 0; i < in.size(); ++i) {
          // the C++ lookup on the same float inputs the shader saw
          const ppi::SegmentColor cpp = t.lookup(in[i].x, in[i].y, in[i].z);
          const ppi::SegmentColor exact =
              ppi::integrateSegment(tf, std::clamp(double(in[i].x), 0.0, 1.0),
                                    std::clamp(double(in[i].y), 0.0, 1.0),
                                    std::min(double(in[i].z), t.maxLength()));
          for (int c = 0; c < 4; ++c) {
            ASSERT_TRUE(std::isfinite(r[i][c])) << i;
            const double want = c < 3 ? cpp.rgb[c] : cpp.alpha;
            const double truth = c < 3 ? exact.rgb[c] : exact.alpha;
            worstVsCpp = std::max(worstVsCpp, std::abs(r[i][c] - want));
            worstVsExact = std::max(worstVsExact, std::abs(r[i][c] - truth));
            worstCppVsExact = std::max(worstCppVsExact, std::abs(want - truth));
          }
        }
        const bool half = format == GL_RGBA16F;
        std::printf("GLSL preint table (%s, %s, %s axis, %s, %zu inputs): max |GLSL - C++| %.2e, "
                    "max |GLSL - exact| %.2e (C++ lookup vs exact %.2e)\n", GetParam().c_str(),
                    preset, axisDefine(axis), half ? "RGBA16F" : "RGBA32F", in.size(), worstVsCpp,
                    worstVsExact, worstCppVsExact);
        // RGBA32F: float coordinates and filter weights against double: ≤ 1.6e-6 measured
        // on llvmpipe (hardware with 8-bit filter weights would differ by up to 1/512 of
        // the step between neighbouring texels: not this tolerance).
        // RGBA16F: values in [0, 1] kept to 11 significant bits: ≤ 4.9e-4 measured (Mesa
        // rounds the float upload towards zero, one half-float step near 1).
        EXPECT_LT(worstVsCpp, half ? 6e-4 : 2e-5) << preset;
      }
    }
  }
}

// Not a test: what 1M lookups cost per texture format (run with PTVR_PREINT_SWEEP=1).
TEST_P(PreintegrationTableGLTest, LookupCostPerFormat) {
  if (!std::getenv("PTVR_PREINT_SWEEP")) GTEST_SKIP() << "set PTVR_PREINT_SWEEP=1";
  const TransferFunction tf = loadTransferFunction("default");
  const ppi::PreintegrationTable t(tf, 0.0, 1.0, 8.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::vector<glm::vec4> in(1 << 20);
  for (auto& v : in) v = glm::vec4(u(rng), u(rng), 8.f * u(rng) * u(rng), 0.f);
  for (GLenum format : {GLenum(GL_RGBA32F), GLenum(GL_RGBA16F), GLenum(GL_RGBA32F), GLenum(GL_RGBA16F)}) {
    const auto start = std::chrono::steady_clock::now();
    run(t, int(tf.nodes().size()), format, in);
    std::printf("%s: 1M lookups (upload, draw, readback) %.1f ms\n",
                format == GL_RGBA16F ? "RGBA16F" : "RGBA32F",
                1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
}

PTVR_INSTANTIATE_BACKENDS(PreintegrationTableGLTest);

}  // namespace
}  // namespace ptvr
