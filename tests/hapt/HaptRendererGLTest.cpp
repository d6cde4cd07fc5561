// The HAPT renderer against analytic images: with constant colour C and attenuation τ
// the exact pixel is C·(1 − exp(−τ·L)), L the length of the pixel's ray inside the
// mesh, whatever the order of the cells. One tetrahedron and a Kuhn-split cube block,
// orthographic and perspective, on every headless backend.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "gl/Context.h"
#include "hapt/HaptParams.h"
#include "hapt/HaptRenderer.h"
#include "io/TransferFunctionFile.h"
#include "../common/StatsChecks.h"
#include "../common/TestScene.h"
#include "HaptTestScenes.h"
#include "sort/testing/SyntheticMeshes.h"
#include "reference/ReferenceRenderer.h"
#include "sort/SorterRegistry.h"
#include "sort/gl/GlSorters.h"
#include "render/Counters.h"

namespace ptvr {
namespace {

using hapt_test::cubeBlock;
using hapt_test::makeScene;

const bool kGlSorters = (registerGlSorters(), true);  // "bitonic", as the front ends have it

using test::counter;
using test::hasNote;

struct Plane {
  glm::dvec3 n;
  double d;  // inside: n·x + d ≥ 0
};

// The convex region's chord along the ray (world units).
double chord(const std::vector<Plane>& planes, const Ray& ray) {
  double t0 = ray.tNear, t1 = ray.tFar;
  for (const auto& p : planes) {
    const double num = glm::dot(p.n, ray.origin) + p.d, den = glm::dot(p.n, ray.direction);
    if (den == 0) {
      if (num < 0) return 0;
      continue;
    }
    const double t = -num / den;
    if (den > 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  return std::max(0.0, t1 - t0);
}

TetMesh singleTet() {
  TetMesh m;
  m.setWorldPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.3, 1}});
  m.tets = {{0, 1, 2, 3}};
  m.arrays = {{"s", {0.f, 1.f, 2.f, 3.f}}};
  return m;
}

std::vector<Plane> tetPlanes(const TetMesh& m) {
  std::vector<Plane> planes;
  const auto& t = m.tets[0];
  for (int f = 0; f < 4; ++f) {
    const glm::dvec3 a = m.worldPosition(t[(f + 1) % 4]), b = m.worldPosition(t[(f + 2) % 4]),
                     c = m.worldPosition(t[(f + 3) % 4]), v = m.worldPosition(t[f]);
    glm::dvec3 n = glm::cross(b - a, c - a);
    if (glm::dot(n, v - a) < 0) n = -n;
    planes.push_back({n, -glm::dot(n, a)});
  }
  return planes;
}

std::vector<Plane> boxPlanes(const Bounds& b) {
  return {{{1, 0, 0}, -b.lo.x}, {{-1, 0, 0}, b.hi.x}, {{0, 1, 0}, -b.lo.y},
          {{0, -1, 0}, b.hi.y}, {{0, 0, 1}, -b.lo.z}, {{0, 0, -1}, b.hi.z}};
}

struct Errors {
  double maxAbs = 0, mean = 0;
  int nan = 0;
};

Errors compare(const ImageRGBA& img, const Scene& scene, const std::vector<Plane>& planes,
               double tau, glm::dvec3 colour) {
  Errors e;
  for (int j = 0; j < img.height; ++j)
    for (int i = 0; i < img.width; ++i) {
      const double alpha = 1 - std::exp(-tau * chord(planes, scene.camera.pixelRay(i, j, img.width, img.height)));
      const float* p = img.at(i, j);
      for (int c = 0; c < 4; ++c) {
        if (!std::isfinite(p[c])) ++e.nan;
        const double want = c < 3 ? colour[c] * alpha : alpha;
        const double d = std::abs(double(p[c]) - want);
        e.maxAbs = std::max(e.maxAbs, d);
        e.mean += d;
      }
    }
  e.mean /= double(img.width) * img.height * 4;
  return e;
}

class HaptRendererGLTest : public ::testing::TestWithParam<std::string> {};

const char* modeName(HaptInterpolation m) { return valueName(m).data(); }  // a literal: terminated

// Thresholds: max |error| is set by silhouette pixels (coverage is decided at the pixel
// centre, where the chord is near 0, so a pixel there is either right or nearly right);
// the mean is float rounding. HAPT's screen-linear interpolation of the thickness is an
// approximation under perspective, hence its looser bound.
void expectClose(const Errors& e, HaptInterpolation mode, bool parallel) {
  const bool loose = mode == HaptInterpolation::Hapt && !parallel;
  EXPECT_EQ(e.nan, 0);
  EXPECT_LT(e.maxAbs, loose ? 0.1 : 3e-3);
  EXPECT_LT(e.mean, loose ? 5e-3 : 2e-4);
}

TEST_P(HaptRendererGLTest, SingleTetMatchesChordImage) {
  const TetMesh mesh = singleTet();
  for (HaptInterpolation mode : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
    HaptRenderer renderer({.backend = GetParam(), .interpolation = mode});
    for (bool parallel : {true, false}) {
      const Scene scene = makeScene(mesh, parallel, 2.0, {1.0, 0.5, 0.25});
      FrameStats stats;
      const ImageRGBA img = renderer.render(scene, stats);
      const Errors e = compare(img, scene, tetPlanes(mesh), 2.0, {1.0, 0.5, 0.25});
      std::printf("single tet (%s, %s, %s): max abs %.2e mean %.2e\n", GetParam().c_str(),
                  modeName(mode), parallel ? "ortho" : "perspective", e.maxAbs, e.mean);
      expectClose(e, mode, parallel);
    }
  }
}

TEST_P(HaptRendererGLTest, CubeBlockMatchesChordImage) {
  const TetMesh mesh = cubeBlock(3, {1e6, -2e6, 5e5});
  for (HaptInterpolation mode : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
    HaptRenderer renderer({.backend = GetParam(), .interpolation = mode});
    for (bool parallel : {true, false}) {
      const Scene scene = makeScene(mesh, parallel, 1.5, {0.2, 0.6, 1.0});
      FrameStats stats;
      const ImageRGBA img = renderer.render(scene, stats);
      const Errors e = compare(img, scene, boxPlanes(mesh.bounds()), 1.5, {0.2, 0.6, 1.0});
      std::printf("cube block, %zu tets (%s, %s, %s): max abs %.2e mean %.2e\n",
                  mesh.cellCount(), GetParam().c_str(), modeName(mode),
                  parallel ? "ortho" : "perspective", e.maxAbs, e.mean);
      expectClose(e, mode, parallel);
    }
  }
}

TEST_P(HaptRendererGLTest, CameraInsideTheMesh) {
  // Cells crossing the near plane and cells around the eye are clipped, not dropped, in
  // both modes (hapt mode sends them down the exact path); the image is the chord from
  // the near plane to the far side of the box.
  const TetMesh mesh = cubeBlock(4, {0, 0, 0});
  Scene scene = makeScene(mesh, false, 1.5, {1.0, 1.0, 1.0});
  test::eyeInsideTheUnitCube(scene.camera);
  for (HaptInterpolation mode : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
    HaptRenderer renderer({.backend = GetParam(), .interpolation = mode});
    FrameStats stats;
    const ImageRGBA img = renderer.render(scene, stats);
    const Errors e = compare(img, scene, boxPlanes(mesh.bounds()), 1.5, {1.0, 1.0, 1.0});
    std::printf("camera inside, %zu tets (%s, %s): max abs %.2e mean %.2e\n", mesh.cellCount(),
                GetParam().c_str(), modeName(mode), e.maxAbs, e.mean);
    if (mode == HaptInterpolation::Exact) {
      expectClose(e, mode, false);
    } else {
      // HAPT's screen-linear thickness is far off for the cells next to the eye, which
      // span much of the 60° view (measured: max 0.32, mean 0.037; the near-plane cells
      // themselves take the exact path and match to 1e-6 when every cell is sent there).
      EXPECT_EQ(e.nan, 0);
      EXPECT_LT(e.maxAbs, 0.4);
      EXPECT_LT(e.mean, 0.05);
    }
  }
}

// The near plane cuts through the block: what lies in front of it is gone, every cell it
// crosses is clipped there (in hapt mode it used to be dropped, leaving a hole).
TEST_P(HaptRendererGLTest, NearPlaneThroughTheMesh) {
  const TetMesh mesh = cubeBlock(4, {0, 0, 0});
  Scene scene = makeScene(mesh, false, 1.5, {1.0, 1.0, 1.0});
  const double toCentre = glm::length(scene.camera.focalPoint - scene.camera.position);
  scene.camera.nearClip = toCentre - 0.1;  // just in front of the centre
  scene.camera.farClip = toCentre + 2.0;
  for (HaptInterpolation mode : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
    HaptRenderer renderer({.backend = GetParam(), .interpolation = mode});
    FrameStats stats;
    const ImageRGBA img = renderer.render(scene, stats);
    const Errors e = compare(img, scene, boxPlanes(mesh.bounds()), 1.5, {1.0, 1.0, 1.0});
    std::printf("near plane through the block (%s, %s): max abs %.2e mean %.2e\n",
                GetParam().c_str(), modeName(mode), e.maxAbs, e.mean);
    expectClose(e, mode, false);
  }
}

// Transfer-function breakpoints inside cells: the segment splitting makes the GPU image
// match the exact CPU reference; the average-τ approximation does not.
TEST_P(HaptRendererGLTest, BreakpointsInsideCellsMatchReference) {
  TetMesh mesh = cubeBlock(4, {0, 0, 0});
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
    const glm::dvec3 p = mesh.worldPosition(std::uint32_t(v));
    mesh.arrays[0].values[v] = float(0.6 * p.x + 0.3 * p.y + 0.1 * p.z);
  }
  Scene scene = makeScene(mesh, false, 1.0, {1, 1, 1});
  scene.tf = TransferFunction({{0.0, {0, 0, 1}, 0.0},
                               {0.3, {0, 1, 0}, 0.5},
                               {0.37, {1, 1, 0}, 12.0},
                               {0.42, {1, 0, 0}, 0.3},
                               {0.7, {1, 0, 1}, 3.0},
                               {1.0, {1, 1, 1}, 0.5}},
                              1.0);
  FrameStats stats;
  const ImageRGBA ref = ReferenceRenderer(RendererOptions{}).render(scene, stats);
  for (bool parallel : {false, true}) {
    scene.camera.parallel = parallel;
    const ImageRGBA want = parallel ? ReferenceRenderer(RendererOptions{}).render(scene, stats) : ref;
    for (HaptIntegration integration :
         {HaptIntegration::Ppi, HaptIntegration::PsiTable, HaptIntegration::Linear,
          HaptIntegration::Preint, HaptIntegration::PreintWhole}) {
      HaptRenderer renderer({.backend = GetParam(), .integration = integration});
      const ImageRGBA got = renderer.render(scene, stats);
      double sum = 0, maxAbs = 0;
      int nan = 0;
      for (std::size_t i = 0; i < got.pixels.size(); ++i) {
        if (!std::isfinite(got.pixels[i])) ++nan;
        const double d = double(got.pixels[i]) - double(want.pixels[i]);
        sum += d * d;
        maxAbs = std::max(maxAbs, std::abs(d));
      }
      const double rmse = std::sqrt(sum / double(got.pixels.size()));
      const char* name = valueName(integration).data();
      std::printf("breakpoints vs reference (%s, %s, %s): RMSE %.2e max abs %.2e\n",
                  GetParam().c_str(), parallel ? "ortho" : "perspective", name, rmse, maxAbs);
      EXPECT_EQ(nan, 0);
      if (integration == HaptIntegration::Ppi) {
        EXPECT_LT(rmse, 2e-4);
        EXPECT_LT(maxAbs, 3e-3);
      }
      if (integration == HaptIntegration::Preint) {
        // the 128×128×64 table's interpolation error across this narrow τ = 12 peak, on
        // the adapted scalar axis read piece by piece (measured RMSE 4.2e-5, max 2.7e-4;
        // preint-whole, the uniform axis in one lookup: RMSE 3.4e-4, max 5.3e-3;
        // PreintegrationTableTest has the table alone)
        EXPECT_LT(rmse, 1e-4);
        EXPECT_LT(maxAbs, 1e-3);
      }
      if (integration == HaptIntegration::PreintWhole) {  // the uniform axis, one fetch
        EXPECT_LT(rmse, 1e-3);
        EXPECT_LT(maxAbs, 1.5e-2);
      }
      if (integration == HaptIntegration::PsiTable) {  // the table's own error (see TableError)
        EXPECT_LT(rmse, 1e-3);
        EXPECT_LT(maxAbs, 1e-2);
      }
    }
  }
}


INSTANTIATE_TEST_SUITE_P(Backends, HaptRendererGLTest, ::testing::ValuesIn(headlessBackends()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace ptvr
