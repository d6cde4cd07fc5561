// The GLSL mirrors against the C++: shaders/hapt_psi.glsl against ppi::psiFloat / psi and
// shaders/hapt_classify.glsl against classifyProjection<float>, on one table of inputs,
// run by shaders/hapt_test.vert (one input per point, rasterisation off, results to an SSBO).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <glm/vec4.hpp>

#include "../gl/GLTestFixture.h"
#include "../gl/VertexKernel.h"
#include "gl/Bindings.h"
#include "gl/Handles.h"
#include "gl/Program.h"
#include "integration/PartialPreintegration.h"
#include "hapt/ProjectionClass.h"

namespace ptvr {
namespace {

class HaptShaderGLTest : public BackendGLTest {
protected:
  // Runs the test shader variant on `inputs`, returning `outputsPerItem` vec4 per item.
  template <class In>
  std::vector<glm::vec4> run(const char* variant, const std::vector<In>& inputs, std::size_t items,
                             std::size_t outputsPerItem, bool perspective = false) {
    Program p = Program::build({.vertex = "hapt_test.vert", .defines = {variant}});
    p.use();
    glProgramUniform1i(p.id(), p.uniform("uPerspective"), perspective ? 1 : 0);
    return test::runVertexKernel(inputs, items, outputsPerItem);
  }
};

TEST_P(HaptShaderGLTest, PsiMatchesCpp) {
  const std::vector<float> grid = {0.f,  1e-9f, 1e-6f, 1e-3f, 0.01f, 0.1f, 0.3f, 0.49f, 0.5f,
                                   0.51f, 0.9f, 1.f,   1.5f,  2.f,   5.f,  10.f, 50.f,  100.f,
                                   1e3f,  1e4f, 1e6f};
  std::vector<glm::vec2> ab;
  for (float a : grid)
    for (float b : grid) ab.emplace_back(a, b);
  for (float a : grid)
    for (float d = 1e-6f; d < 2e3f; d *= 10.f) {
      ab.emplace_back(a, a + d);
      ab.emplace_back(a + d, a);
    }
  const auto r = run("HAPT_TEST_PSI", ab, ab.size(), 1);
  double worstVsFloat = 0, worstVsDouble = 0, worstErfcx = 0, worstDawson = 0;
  for (std::size_t i = 0; i < ab.size(); ++i) {
    const float a = ab[i].x, b = ab[i].y;
    ASSERT_TRUE(std::isfinite(r[i].x)) << a << " " << b;
    EXPECT_GE(r[i].x, r[i].w) << a << " " << b;  // ζ ≤ Ψ
    EXPECT_LE(r[i].x, 1.f) << a << " " << b;
    const double exact = ppi::psi(a, b);
    worstVsFloat = std::max(worstVsFloat, std::abs(r[i].x - ppi::psiFloat(a, b)) / exact);
    worstVsDouble = std::max(worstVsDouble, std::abs(r[i].x - exact) / exact);
    worstErfcx = std::max(worstErfcx, std::abs(r[i].y - ppi::erfcx(a)) / ppi::erfcx(a));
    if (a > 0) worstDawson = std::max(worstDawson, std::abs(r[i].z - ppi::dawson(a)) / ppi::dawson(a));
  }
  std::printf("GLSL psi (%s): max relative difference %.2e vs psiFloat, %.2e vs psi(double); "
              "erfcx %.2e dawson %.2e\n", GetParam().c_str(), worstVsFloat, worstVsDouble,
              worstErfcx, worstDawson);
  EXPECT_LT(worstVsFloat, 1e-5);
  EXPECT_LT(worstVsDouble, 2e-5);
}

TEST_P(HaptShaderGLTest, ClassificationMatchesCpp) {
  for (bool perspective : {false, true}) {
    std::vector<std::array<glm::vec3, 4>> tets = {
        {glm::vec3(0, 0, -1), glm::vec3(1, 0, -1), glm::vec3(0, 1, -1), glm::vec3(0.25, 0.25, -2)},
        {glm::vec3(-1, 0, -1), glm::vec3(1, 0, -1), glm::vec3(0, -1, -3), glm::vec3(0, 1, -3)},
        {glm::vec3(0, 0, -1), glm::vec3(2, 0, -1), glm::vec3(1, 0, -1), glm::vec3(1, 1, -2)},
        {glm::vec3(0, 0, -1), glm::vec3(0, 0, -1), glm::vec3(1, 0, -2), glm::vec3(0, 1, -2)},
        {glm::vec3(0, 0, -1), glm::vec3(0, 1, -2), glm::vec3(0, 2, -1), glm::vec3(0, 0.5, -3)}};
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1, 1), depth(2, 5);
    for (int n = 0; n < 500; ++n) {
      std::array<glm::vec3, 4> t;
      for (auto& v : t) v = glm::vec3(u(rng), u(rng), -depth(rng));
      tets.push_back(t);
    }
    std::vector<glm::vec4> in;
    for (const auto& t : tets)
      for (int k = 0; k < 4; ++k) in.emplace_back(t[k], float(k + 1));
    const auto r = run("HAPT_TEST_CLASSIFY", in, tets.size(), 3, perspective);
    int mismatches = 0;
    double worstThickness = 0;
    for (std::size_t i = 0; i < tets.size(); ++i) {
      const auto c = hapt::classifyProjection(tets[i], {1.f, 2.f, 3.f, 4.f}, perspective);
      const glm::vec4 g0 = r[3 * i], g1 = r[3 * i + 1], g2 = r[3 * i + 2];
      if (int(g0.x) != int(c.kind)) {
        ++mismatches;
        continue;
      }
      const double tol = 1e-5 * (1 + c.thickness);
      worstThickness = std::max(worstThickness, double(std::abs(g0.y - c.thickness)));
      EXPECT_NEAR(g0.y, c.thickness, tol) << i;
      EXPECT_NEAR(g0.z, c.frontScalar, 1e-4) << i;
      EXPECT_NEAR(g0.w, c.backScalar, 1e-4) << i;
      EXPECT_NEAR(g1.x, c.thickPoint.x, 1e-5) << i;
      EXPECT_NEAR(g1.y, c.thickPoint.y, 1e-5) << i;
      EXPECT_NEAR(g1.z, c.front.z, 1e-5) << i;
      EXPECT_NEAR(g1.w, c.back.z, 1e-5) << i;
      for (int k = 0; k < hapt::triangleCount(c.kind); ++k)
        EXPECT_EQ(int(g2[k]), c.triangles[k][0] + 4 * c.triangles[k][1]) << i << " " << k;
    }
    std::printf("GLSL classification (%s, %s): %zu tets, %d class mismatches, worst thickness "
                "difference %.1e\n", GetParam().c_str(), perspective ? "perspective" : "ortho",
                tets.size(), mismatches, worstThickness);
    EXPECT_EQ(mismatches, 0);
    EXPECT_EQ(int(r[0].x), 3);   // class 1
    EXPECT_EQ(int(r[3].x), 4);   // class 2
    if (!perspective) {
      EXPECT_EQ(int(r[6].x), 2);   // vertex on edge
      EXPECT_EQ(int(r[9].x), 1);   // coincident
      EXPECT_EQ(int(r[12].x), 0);  // empty
    }
  }
}

PTVR_INSTANTIATE_BACKENDS(HaptShaderGLTest);

}  // namespace
}  // namespace ptvr
