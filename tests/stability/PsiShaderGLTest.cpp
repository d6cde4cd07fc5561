// The GLSL Ψ (shaders/hapt_psi.glsl: haptPsi, and haptPsiLookup with the 512² R32F table
// texture and GL's bilinear filtering) on the issue-7 input cases (PsiCases.h), run in a
// vertex shader with rasterisation off, against the long-double reference. Figures per
// case on stdout ("PSI-GLSL"). The test shader is written here and goes through the same
// preprocessing (#include, #define) as the renderer's shaders.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "../gl/GLTestFixture.h"
#include "../gl/VertexKernel.h"
#include "gl/Bindings.h"
#include "gl/Handles.h"
#include "gl/Program.h"
#include "integration/PartialPreintegration.h"
#include "stability/PsiCases.h"

namespace ptvr::stability {
namespace {

const char* kTestShader = R"(#version 450 core
#include "bindings.glsl"
#include "hapt_psi.glsl"
layout(std430, binding = PTVR_BINDING_SSBO_SCRATCH) readonly buffer Inputs { vec2 ab[]; };
layout(std430, binding = PTVR_BINDING_SSBO_KEYS) writeonly buffer Outputs { vec4 result[]; };
void main() {
  vec2 v = ab[gl_VertexID];
  float zeta = exp(-0.5 * (haptSanitise(v.x) + haptSanitise(v.y)));
#ifdef HAPT_PSI_TABLE
  float p = haptPsiLookup(v.x, v.y);
#else
  float p = haptPsi(v.x, v.y);
#endif
#ifdef STABILITY_SEGMENT
  // front colour red, back colour green, unit length: (1 − Ψ, Ψ − ζ, ·, 1 − ζ)
  result[gl_VertexID] = haptLinearSegment(vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0), v.x, v.y, 1.0);
#else
  result[gl_VertexID] = vec4(p, zeta, 0.0, 0.0);
#endif
  gl_Position = vec4(0.0);
}
)";

Program buildTestProgram(bool table, bool segment = false) {
  std::vector<std::string> defines;
  if (table) defines.push_back("HAPT_PSI_TABLE");
  if (segment) defines.push_back("STABILITY_SEGMENT");
  return Program::build({.vertex = "stability_psi.vert", .defines = defines,
                         .reader = test::inlineShaderReader("stability_psi.vert", kTestShader)});
}

// The reference per case and pair, at the float-rounded inputs, computed once for both
// tests and both backends.
const std::vector<std::vector<PsiRef>>& floatReferences() {
  static const std::vector<std::vector<PsiRef>> refs = [] {
    std::vector<std::vector<PsiRef>> r;
    for (const PsiCase& c : psiCases()) {
      r.emplace_back();
      for (const auto& [a, b] : c.pairs())
        r.back().push_back(psiReference(sanitiseLD(float(a), kFloatCap), sanitiseLD(float(b), kFloatCap)));
    }
    return r;
  }();
  return refs;
}

class PsiShaderGLTest : public BackendGLTest {
protected:
  // (Ψ, ζ) per input, from the GLSL.
  std::vector<glm::vec4> run(bool table, const std::vector<glm::vec2>& ab, bool segment = false) {
    Program p = buildTestProgram(table, segment);
    p.use();
    GLTexture tex;
    if (table) {  // as HaptRenderer uploads it
      const ppi::PsiTable t(512);
      tex = GLTexture::create(GL_TEXTURE_2D);
      glTextureStorage2D(tex.id(), 1, GL_R32F, t.size(), t.size());
      glTextureSubImage2D(tex.id(), 0, 0, 0, t.size(), t.size(), GL_RED, GL_FLOAT, t.values().data());
      glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      glBindTextureUnit(binding::texPsi, tex.id());
    }
    return test::runVertexKernel(ab, ab.size());
  }
  void closedForm();
  void table();
  void segmentWeights();
};

void PsiShaderGLTest::closedForm() {
  const auto cases = psiCases();
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const PsiCase& c = cases[k];
    std::vector<glm::vec2> ab;
    for (const auto& [a, b] : c.pairs()) ab.emplace_back(float(a), float(b));
    const auto r = run(false, ab);
    double worst = 0, wa = 0, wb = 0, worstVsCpu = 0;
    int nonFinite = 0, outOfBounds = 0, measured = 0;
    for (std::size_t i = 0; i < ab.size(); ++i) {
      const float a = ab[i].x, b = ab[i].y, p = r[i].x, zeta = r[i].y;
      if (!std::isfinite(p)) ++nonFinite;
      if (!(p >= zeta * (1 - 1e-6f) && p <= 1.f)) ++outOfBounds;
      if (!(std::isfinite(a) && std::isfinite(b) && a <= kFloatCap && b <= kFloatCap)) continue;
      const PsiRef& ref = floatReferences()[k][i];
      if (ref.value < LD(std::numeric_limits<float>::min())) continue;
      ++measured;
      const double e = double(std::abs(LD(p) - ref.value) / ref.value);
      if (e > worst) worst = e, wa = a, wb = b;
      worstVsCpu = std::max(worstVsCpu, double(std::abs(p - ppi::psiFloat(a, b)) / ref.value));
    }
    std::printf("PSI-GLSL %s | %-26s | %5d measured | rel %.2e (a=%.3g b=%.3g) | vs psiFloat %.2e "
                "| nonfinite %d | out of [zeta,1] %d\n", GetParam().c_str(), c.name.c_str(),
                measured, worst, wa, wb, worstVsCpu, nonFinite, outOfBounds);
    EXPECT_EQ(nonFinite, 0) << c.name;
    EXPECT_EQ(outOfBounds, 0) << c.name;
    EXPECT_LE(worst, 1e-5) << c.name << ": GLSL Ψ worst at a=" << wa << " b=" << wb;
  }
}

void PsiShaderGLTest::table() {
  const ppi::PsiTable cpuTable(512);
  const auto cases = psiCases();
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const PsiCase& c = cases[k];
    std::vector<glm::vec2> ab;
    for (const auto& [a, b] : c.pairs()) ab.emplace_back(float(a), float(b));
    const auto r = run(true, ab);
    double worst = 0, wa = 0, wb = 0, worstVsCpu = 0;
    int nonFinite = 0, outOfBounds = 0;
    for (std::size_t i = 0; i < ab.size(); ++i) {
      const float a = ab[i].x, b = ab[i].y, p = r[i].x, zeta = r[i].y;
      if (!std::isfinite(p)) ++nonFinite;
      if (!(p >= zeta * (1 - 1e-6f) && p <= 1.f)) ++outOfBounds;
      const PsiRef& ref = floatReferences()[k][i];
      const double e = double(std::abs(LD(p) - ref.value));
      if (e > worst) worst = e, wa = a, wb = b;
      worstVsCpu = std::max(worstVsCpu, std::abs(double(p) - cpuTable.lookup(a, b)));
    }
    std::printf("PSI-TABLE-GLSL %s | %-26s | %5zu pairs | abs %.2e (a=%.3g b=%.3g) | vs "
                "PsiTable::lookup %.2e | nonfinite %d | out of [zeta,1] %d\n", GetParam().c_str(),
                c.name.c_str(), ab.size(), worst, wa, wb, worstVsCpu, nonFinite, outOfBounds);
    EXPECT_EQ(nonFinite, 0) << c.name;
    EXPECT_EQ(outOfBounds, 0) << c.name;
    // GL's bilinear weights may be quantised (8 bits is common on GPUs): allow the C++
    // table's tolerance plus 1/256 of a texel step
    EXPECT_LE(worst, c.tableTolerance * 1.5) << c.name << ": GLSL table Ψ worst at a=" << wa << " b=" << wb;
  }
}

// The segment's three weights (1 − Ψ, Ψ − ζ, α), each against the reference relative to
// itself (segmentWeightReference in PsiReference.h): what a cell of small optical depth
// contributes must be right relative to its size, or 10⁴ of them add up a bias
// (AccumulationGLTest).
void PsiShaderGLTest::segmentWeights() {
  std::vector<glm::vec2> ab;
  for (double a : segmentWeightDepths())
    for (double b : segmentWeightDepths()) ab.emplace_back(float(a), float(b));
  const auto r = run(false, ab, true);
  double worst[3] = {0, 0, 0};
  glm::vec2 at[3] = {glm::vec2(0.f), glm::vec2(0.f), glm::vec2(0.f)};
  for (std::size_t i = 0; i < ab.size(); ++i) {
    const LD a = ab[i].x, b = ab[i].y;
    if (a + b == 0) continue;
    const LD want[3] = {segmentWeightReference(a, b, 0), segmentWeightReference(a, b, 1), segmentWeightReference(a, b, 2)};
    const float got[3] = {r[i].x, r[i].y, r[i].w};
    for (int k = 0; k < 3; ++k) {
      const double e = double(std::abs(LD(got[k]) - want[k]) / want[k]);
      if (e > worst[k]) worst[k] = e, at[k] = ab[i];
    }
  }
  std::printf("SEGMENT-GLSL %s | a, b in {0} + [1e-10, 100] | relative error: 1-Psi %.2e (a=%.3g b=%.3g), "
              "Psi-zeta %.2e (a=%.3g b=%.3g), alpha %.2e (a=%.3g b=%.3g)\n", GetParam().c_str(),
              worst[0], at[0].x, at[0].y, worst[1], at[1].x, at[1].y, worst[2], at[2].x, at[2].y);
  EXPECT_LE(worst[0], 1e-5) << "1 - Psi at a=" << at[0].x << " b=" << at[0].y;
  EXPECT_LE(worst[1], 1e-5) << "Psi - zeta at a=" << at[1].x << " b=" << at[1].y;
  EXPECT_LE(worst[2], 1e-5) << "alpha at a=" << at[2].x << " b=" << at[2].y;
}

// One test per backend, so that the long-double references (the cost) are computed once
// per process under ctest.
TEST_P(PsiShaderGLTest, MatchesHighPrecision) {
  {
    SCOPED_TRACE("haptPsi (closed form)");
    closedForm();
  }
  {
    SCOPED_TRACE("haptPsiLookup (512² table)");
    table();
  }
  {
    SCOPED_TRACE("haptSegmentWeights");
    segmentWeights();
  }
}

PTVR_INSTANTIATE_BACKENDS(PsiShaderGLTest);

}  // namespace
}  // namespace ptvr::stability
