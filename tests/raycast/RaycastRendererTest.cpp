// The raycast renderer's CPU backend against the exact double reference on the scenes the
// reference is itself checked on (tests/reference): convex grids in perspective and
// parallel projection, a ring and a C shape (re-entries), the eye inside the mesh, the
// near plane through it, far from the origin and tiny, iso-surfaces with and without the
// volume. With early termination off the walk differs from the reference by float
// rounding only (positions, edge tests, float Ψ); the bounds below are per channel on
// premultiplied RGBA, about ten times the worst measured (1e-6). With the default termination
// (0.99) a pixel can lose at most what lies behind opacity 0.99: 0.01.
#include "raycast/RaycastRenderer.h"

#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "../reference/TestMeshes.h"
#include "TestRenders.h"
#include "../reference/TestScenes.h"
#include "core/Error.h"
#include "raycast/RaycastParams.h"
#include "reference/ReferenceRenderer.h"
#include "render/Counters.h"
#include "scene/ViewOptions.h"

namespace ptvr {
namespace {

using test::raycast;
using test::reference;

using reference::test::constantTf;
using reference::test::cubeGridMesh;
using reference::test::cShapedMesh;
using reference::test::eyeInsideTheCubes;
using reference::test::eyeInsideTheRing;
using reference::test::ringMesh;
using reference::test::turnedSceneFor;
using reference::test::wavyField;
using reference::test::peakTf;
using reference::test::sceneFor;

double counterOf(const FrameStats& stats, const char* name) {
  for (const auto& [n, v] : stats.counters)
    if (n == name) return v;
  return -1;
}

struct Diff {
  double maxAbs = 0, rmse = 0;
};

Diff diff(const ImageRGBA& a, const ImageRGBA& b) {
  Diff d;
  double sum = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const double e = std::abs(double(a.pixels[i]) - double(b.pixels[i]));
    d.maxAbs = std::max(d.maxAbs, std::isfinite(e) ? e : 1e30);
    sum += e * e;
  }
  d.rmse = std::sqrt(sum / double(a.pixels.size()));
  return d;
}

// Renders s both ways and checks the largest difference.
void expectMatchesReference(const Scene& s, double maxAbs, const std::string& what) {
  const Diff d = diff(raycast(s), reference(s));
  std::printf("RAYCAST %s: max %.3g rmse %.3g\n", what.c_str(), d.maxAbs, d.rmse);
  EXPECT_LE(d.maxAbs, maxAbs) << what << " (rmse " << d.rmse << ")";
}

TEST(RaycastRendererTest, KuhnGridMatchesReference) {
  const TetMesh mesh = cubeGridMesh({5, 4, 3}, {-1.2, -1, -0.8}, 0.5, [](int, int, int) { return true; }, wavyField);
  for (const bool parallel : {false, true}) {
    Scene s = sceneFor(mesh, peakTf(), 40, 32);
    s.camera.azimuth(35);
    s.camera.elevation(20);
    s.camera.orthogonalizeViewUp();
    s.camera.parallel = parallel;
    s.camera.resetClippingRange(mesh.bounds());
    expectMatchesReference(s, 1e-5, parallel ? "grid parallel" : "grid perspective");
  }
}

TEST(RaycastRendererTest, AxisAlignedViewsOfAGridMatchReference) {
  // Rays along grid faces and through grid edges: the knife-edge views of tests/stability.
  const TetMesh mesh = cubeGridMesh({4, 4, 4}, {0, 0, 0}, 0.25, [](int, int, int) { return true; }, wavyField);
  for (const bool parallel : {true, false}) {
    Scene s = sceneFor(mesh, constantTf(1.5), 33, 33);
    s.camera.parallel = parallel;
    s.camera.resetClippingRange(mesh.bounds());
    expectMatchesReference(s, 1e-5, parallel ? "axis parallel" : "axis perspective");
  }
}

TEST(RaycastRendererTest, RingReentersTheBoundary) {
  const TetMesh mesh = ringMesh();
  const Scene s = turnedSceneFor(mesh, peakTf(), 24, 24, 0, -70);
  expectMatchesReference(s, 1e-5, "ring");
  FrameStats stats;
  raycast(s, 1.f, &stats);
  EXPECT_GE(counterOf(stats, counter::kBoundaryReentries), 20);
  EXPECT_EQ(counterOf(stats, counter::kWalkStepLimits), 0);
}

TEST(RaycastRendererTest, CShapedMeshMatchesReference) {
  const TetMesh mesh = cShapedMesh();
  expectMatchesReference(turnedSceneFor(mesh, peakTf(), 24, 20, 75, -20), 1e-5, "C shape");
}

TEST(RaycastRendererTest, EyeInsideAndNearPlaneThroughTheMesh) {
  const TetMesh mesh = cubeGridMesh({3, 3, 3}, {0, 0, 0}, 1.0, [](int, int, int) { return true; },
                                    [](const glm::dvec3& p) { return 0.3 + 0.1 * p.x + 0.05 * p.y * p.z; });
  Scene s = sceneFor(mesh, peakTf(), 32, 24);
  eyeInsideTheCubes(s.camera);
  expectMatchesReference(s, 1e-5, "eye inside");
  Scene cut = sceneFor(mesh, peakTf(), 32, 24);
  cut.camera.azimuth(30);
  cut.camera.resetClippingRange(mesh.bounds());
  cut.camera.nearClip = cut.camera.distance() - 0.7;
  expectMatchesReference(cut, 1e-5, "near plane cut");
  const TetMesh ring = ringMesh();
  Scene r = sceneFor(ring, peakTf(), 24, 16);
  eyeInsideTheRing(r.camera);
  expectMatchesReference(r, 1e-5, "eye inside the ring");
}

TEST(RaycastRendererTest, FarFromTheOriginAndTinyScaleMatchReference) {
  for (const auto& [offset, scale] : {std::pair{1e7, 1.0}, std::pair{0.0, 1e-6}, std::pair{-3e5, 1e4}}) {
    TetMesh mesh = cubeGridMesh({4, 3, 3}, {-1, -0.7, -0.6}, 0.5, [](int, int, int) { return true; }, wavyField);
    std::vector<glm::dvec3> world;
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
      world.push_back(glm::dvec3(offset) + scale * mesh.worldPosition(std::uint32_t(v)));
    mesh.setWorldPositions(world);
    mesh.invalidate();
    Scene s = sceneFor(mesh, TransferFunction(peakTf().nodes(), scale), 32, 24);
    s.camera.azimuth(40);
    s.camera.elevation(15);
    s.camera.orthogonalizeViewUp();
    s.camera.resetClippingRange(mesh.bounds());
    expectMatchesReference(s, 1e-5, "offset " + std::to_string(offset) + " scale " + std::to_string(scale));
  }
}

TEST(RaycastRendererTest, IsoSurfacesWithAndWithoutTheVolume) {
  const TetMesh mesh = cubeGridMesh({4, 4, 3}, {-1, -1, -0.75}, 0.5, [](int, int, int) { return true; }, wavyField);
  for (const bool volume : {true, false})
    for (const bool headlight : {true, false}) {
      Scene s = sceneFor(mesh, peakTf(), 36, 30);
      s.camera.azimuth(30);
      s.camera.elevation(25);
      s.camera.orthogonalizeViewUp();
      s.camera.resetClippingRange(mesh.bounds());
      s.isoSurfaces = {{0.45, {1, 0.5, 0}, 0.6}, {0.62, {0.2, 0.4, 1}, 0.8}};
      s.volume = volume;
      if (!headlight) {
        s.light.headlight = false;
        s.light.position = {3, 2, 4};
      }
      FrameStats stats;
      raycast(s, 1.f, &stats);
      EXPECT_GT(counterOf(stats, counter::kIsoHits), 100);
      expectMatchesReference(s, 1e-5, std::string("iso ") + (volume ? "volume" : "no volume") +
                                          (headlight ? " headlight" : " point light"));
    }
}

TEST(RaycastRendererTest, EarlyTerminationLosesAtMostWhatLiesBehindTheLimit) {
  const TetMesh mesh = cubeGridMesh({4, 4, 4}, {-1, -1, -1}, 0.5, [](int, int, int) { return true; }, wavyField);
  Scene s = sceneFor(mesh, constantTf(4.0), 32, 32);
  s.camera.azimuth(20);
  s.camera.elevation(10);
  s.camera.orthogonalizeViewUp();
  s.camera.resetClippingRange(mesh.bounds());
  FrameStats full, early;
  const ImageRGBA a = raycast(s, 1.f, &full), b = raycast(s, 0.99f, &early);
  const Diff d = diff(a, b);
  std::printf("RAYCAST early termination 0.99: max %.3g rmse %.3g, steps %g -> %g\n", d.maxAbs,
              d.rmse, counterOf(full, counter::kCellSegments), counterOf(early, counter::kCellSegments));
  EXPECT_LE(d.maxAbs, 0.01);
  EXPECT_GT(d.maxAbs, 0.0);
  EXPECT_GT(counterOf(early, counter::kTerminatedRays), 100);
  EXPECT_EQ(counterOf(full, counter::kTerminatedRays), 0);
  EXPECT_LT(counterOf(early, counter::kCellSegments), 0.8 * counterOf(full, counter::kCellSegments));
}

TEST(RaycastRendererTest, CountersAndTransparentCells) {
  const TetMesh mesh = cubeGridMesh({4, 4, 4}, {-1, -1, -1}, 0.5, [](int, int, int) { return true; }, wavyField);
  Scene s = sceneFor(mesh, peakTf(), 16, 16);
  FrameStats stats;
  raycast(s, 0.99f, &stats);
  EXPECT_EQ(counterOf(stats, counter::kRays), 256);
  EXPECT_GT(counterOf(stats, counter::kStepsPerRay), 1);
  EXPECT_GE(counterOf(stats, counter::kBoundaryEntries), 100);
  // Rays of this axis view pass exactly through grid vertices: a few cells take the
  // fallback exit (as in the reference), and the image still matches.
  EXPECT_LE(counterOf(stats, counter::kWalkFallbacks), 32);
  EXPECT_LE(diff(raycast(s), reference(s)).maxAbs, 1e-5);
  // Values in [0.55, 0.8) have zero opacity under the narrow-peak function below.
  Scene t = s;
  t.tf = TransferFunction({{0.0, {1, 1, 1}, 0.0}, {0.55, {1, 1, 1}, 0.0}, {0.6, {1, 0, 0}, 1.0},
                           {0.65, {1, 1, 1}, 0.0}, {1.0, {1, 1, 1}, 0.0}});
  FrameStats culled, stepped;
  const ImageRGBA img = raycast(t, 1.f, &culled);
  EXPECT_GT(counterOf(culled, counter::kCellsCulled), 0);
  // --skip-empty off: the culled cells are stepped through (transparent steps), the
  // others integrated.
  RaycastRenderer noSkip(RaycastConfig{.device = test::kRaycastTestDevice, .maxOpacity = 1.f, .skipEmpty = false,
                                       .threads = 2});
  const ImageRGBA steppedImg = noSkip.render(t, stepped);
  EXPECT_GT(counterOf(stepped, counter::kTransparentSteps), 0);
  EXPECT_LT(counterOf(stepped, counter::kTransparentSteps), counterOf(stepped, counter::kCellSegments));
  EXPECT_EQ(counterOf(stats, counter::kTransparentSteps), 0);
  EXPECT_LE(diff(steppedImg, reference(t)).maxAbs, 1e-5);
  // on (the default): the walk leaves at the first culled cell and is re-entered past the
  // run, so it takes no transparent step and fewer steps (a ray through culled cells
  // alone is not walked at all); the same image.
  EXPECT_EQ(counterOf(culled, counter::kTransparentSteps), 0);
  EXPECT_LT(counterOf(culled, counter::kCellSegments), counterOf(stepped, counter::kCellSegments));
  EXPECT_GT(counterOf(culled, counter::kBoundaryEntries), 0);
  EXPECT_LE(diff(img, reference(t)).maxAbs, 1e-5);
  EXPECT_LE(diff(img, steppedImg).maxAbs, 1e-5);
}

// A constant array under a preset (`ptvr render` of an array that `ptvr info` calls
// CONSTANT): the preset is centred on the value (scene/ViewOptions.cpp), so the image is
// the preset's middle everywhere, as the reference draws it, not a step at the value that
// float rounding of the interpolated scalar crosses at random (it was speckled: RMSE 0.14
// against the reference on Oxygen Post's Density).
TEST(RaycastRendererTest, AConstantArrayRendersAsOneColour) {
  const TetMesh mesh = cubeGridMesh({4, 4, 4}, {-1, -1, -1}, 0.5, [](int, int, int) { return true; },
                                    [](const glm::dvec3&) { return 1.0; });
  scene::ViewOptions view;
  view.size = "40,30";
  view.camera.azimuth = 30;
  view.camera.elevation = 20;
  const Scene s = scene::makeScene(mesh, view);
  EXPECT_LT(s.tf.lo(), 1.0);
  EXPECT_GT(s.tf.hi(), 1.0);
  const Diff d = diff(raycast(s), reference(s));
  std::printf("RAYCAST constant array: max %.3g rmse %.3g\n", d.maxAbs, d.rmse);
  EXPECT_LE(d.maxAbs, 1e-5);
}

TEST(RaycastRendererTest, ParamsAreDeclaredAndChecked) {
  RendererOptions options;
  EXPECT_EQ(raycastConfig(options).maxOpacity, 0.999f);
  options.params["max-opacity"] = "1";
  EXPECT_EQ(raycastConfig(options).maxOpacity, 1.f);
  options.params["max-opacity"] = "2";
  try {
    raycastConfig(options);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--max-opacity"), std::string::npos) << e.what();
  }
  checkDeclaration("raycast", raycastParams());
  // --device: auto by default; cpu and gpu as given; the GL backend's name goes with it.
  RendererOptions devices;
  EXPECT_EQ(raycastConfig(devices).device, RaycastDevice::Auto);
  devices.params["device"] = "gpu";
  devices.backend = "osmesa";
  EXPECT_EQ(raycastConfig(devices).device, RaycastDevice::Gpu);
  EXPECT_EQ(raycastConfig(devices).backend, "osmesa");
  devices.params["device"] = "cpu";
  EXPECT_EQ(raycastConfig(devices).device, RaycastDevice::Cpu);
  devices.params["device"] = "tpu";
  try {
    raycastConfig(devices);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--device"), std::string::npos) << e.what();
  }
}

TEST(RaycastRendererTest, BadSceneMessages) {
  RaycastRenderer r;
  FrameStats stats;
  Scene s;
  try {
    r.render(s, stats);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no mesh"), std::string::npos);
  }
  const TetMesh mesh = cubeGridMesh({1, 1, 1}, {0, 0, 0}, 1.0, [](int, int, int) { return true; }, wavyField);
  s = sceneFor(mesh, peakTf(), 0, 4);
  try {
    r.render(s, stats);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("0x4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ptvr
