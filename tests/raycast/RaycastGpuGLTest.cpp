// raycast's two backends against each other (issue #16: "both backends give the same
// image within float noise, tested on both here"): the GL compute walk
// (shaders/raycast_walk.comp, --device gpu) on every headless backend, and the CPU walk,
// on one scene each of what the walk must get right: re-entries into a non-convex mesh,
// the eye inside, iso-surfaces lit and unlit and without the volume, early termination,
// Scene::front and Scene::region (bricks), a time step (new scalars) and a transfer
// function change (a new cull), an image wider than one chunk. The images must agree to
// kMax per channel (measured: ≤ 2e-6; float Ψ and shading in GLSL against C++), and
// the walks' counters exactly: the same steps, entries, re-entries, terminations, pieces
// and iso hits. The GL device is named in the frame's note.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../reference/TestMeshes.h"
#include "../reference/TestScenes.h"
#include "../common/StatsChecks.h"
#include "core/Error.h"
#include "gl/Context.h"
#include "image/ImageCompare.h"
#include "raycast/gl/GlWalk.h"
#include "raycast/RaycastRenderer.h"
#include "render/Counters.h"

namespace ptvr {
namespace {

using reference::test::constantTf;
using reference::test::cubeGridMesh;
using reference::test::eyeInsideTheRing;
using reference::test::peakTf;
using reference::test::ringMesh;
using reference::test::sceneFor;
using reference::test::turnedSceneFor;
using reference::test::wavyField;

constexpr double kMax = 1e-5;

class RaycastGpuGLTest : public ::testing::TestWithParam<std::string> {
protected:
  std::unique_ptr<RaycastRenderer> cpu, gpu;
  void SetUp() override { useTermination(1.f); }
  void useTermination(float m) {
    cpu = std::make_unique<RaycastRenderer>(RaycastConfig{.device = RaycastDevice::Cpu, .maxOpacity = m, .threads = 2});
    gpu = std::make_unique<RaycastRenderer>(
        RaycastConfig{.device = RaycastDevice::Gpu, .maxOpacity = m, .threads = 2, .backend = GetParam()});
  }

  // Both backends on `s`: images within kMax, the walks' counters equal.
  void expectSame(const Scene& s, const std::string& what) {
    FrameStats a, b;
    const ImageRGBA want = cpu->render(s, a), got = gpu->render(s, b);
    const ImageDiff d = compareImages(got, want);
    std::printf("RAYCAST GPU %-8s %-28s max %.2e rmse %.2e\n", GetParam().c_str(), what.c_str(), d.maxAbs, d.rmse);
    EXPECT_LE(d.maxAbs, kMax) << what << ": at pixel (" << d.worstX << ", " << d.worstY << ") channel "
                              << d.worstChannel;
    for (const char* name : {counter::kRays, counter::kCellSegments, counter::kTransparentSteps,
                             counter::kBoundaryEntries, counter::kBoundaryReentries, counter::kTerminatedRays,
                             counter::kWalkFallbacks, counter::kWalkStepLimits, counter::kPieces, counter::kIsoHits})
      EXPECT_EQ(test::counter(b, name), test::counter(a, name)) << what << ": " << name;
    bool named = false;
    for (const auto& n : b.notes) named = named || n.find("raycast: device gpu (--device gpu), ") == 0;
    EXPECT_TRUE(named) << what << ": no device note";
  }
};

TEST_P(RaycastGpuGLTest, SameImageAndWalkAsTheCpuBackend) {
  const TetMesh ring = ringMesh();
  expectSame(turnedSceneFor(ring, peakTf(), 40, 40, 0, -70), "ring (re-entries)");
  Scene inside = sceneFor(ring, peakTf(), 32, 24);
  eyeInsideTheRing(inside.camera);
  expectSame(inside, "eye inside the ring");

  TetMesh grid = cubeGridMesh({5, 4, 4}, {-1, -1, -0.75}, 0.5, [](int, int, int) { return true; }, wavyField);
  Scene s = sceneFor(grid, peakTf(), 48, 36);
  s.camera.azimuth(30);
  s.camera.elevation(25);
  s.camera.orthogonalizeViewUp();
  s.camera.resetClippingRange(grid.bounds());
  expectSame(s, "grid, peak");
  s.camera.parallel = true;
  expectSame(s, "grid, parallel");
  s.camera.parallel = false;

  s.isoSurfaces = {{0.45, {1, 0.5, 0}, 0.6}, {0.62, {0.2, 0.4, 1}, 0.8}};
  expectSame(s, "iso, headlight");
  s.light.headlight = false;
  s.light.position = {3, 2, 4};
  expectSame(s, "iso, point light");
  s.volume = false;
  expectSame(s, "iso, no volume");
  s.light = Light{};
  s.light.diffuse = s.light.specular = 0;  // unlit: no gradients
  expectSame(s, "iso, unlit");
  s.volume = true;
  // Two surfaces at one value: met in the same order by both walks in both directions.
  s.isoSurfaces = {{0.5, {1, 0, 0}, 0.5}, {0.5, {0, 0, 1}, 0.5}};
  expectSame(s, "iso, equal values");
  s.isoSurfaces.clear();

  // A transfer function that culls cells (transparent steps), then a time step.
  s.tf = TransferFunction({{0.0, {0, 0, 0}, 0}, {0.55, {0, 0, 0}, 0}, {0.6, {1, 0.6, 0.2}, 3}, {1, {1, 1, 1}, 3}}, 1);
  expectSame(s, "culled cells");
  for (float& v : grid.arrays[0].values) v = 1.f - v;
  ++grid.arrays[0].revision;
  expectSame(s, "a time step");

  // Early termination, and behind an image in front of a brick's region.
  useTermination(0.99f);
  s.tf = constantTf(4.0);
  expectSame(s, "early termination 0.99");
  ImageRGBA front(s.width, s.height);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) front.at(x, y)[3] = float(x) / float(s.width);
  const PixelRect region{5, 3, 40, 30};
  s.front = &front;
  s.region = region;
  expectSame(s, "front and region");
}

// Wider than one chunk of the walk's per-pixel buffers (GlWalk::kChunkPixels): rows split
// across dispatches.
TEST_P(RaycastGpuGLTest, ImagesLargerThanOneChunk) {
  const TetMesh grid = cubeGridMesh({3, 3, 3}, {-1, -1, -1}, 0.7, [](int, int, int) { return true; }, wavyField);
  Scene s = sceneFor(grid, peakTf(), 700, 120);
  s.camera.azimuth(20);
  s.camera.orthogonalizeViewUp();
  s.camera.resetClippingRange(grid.bounds());
  ASSERT_GT(std::size_t(s.width) * std::size_t(s.height), raycast::GlWalk::kChunkPixels);
  expectSame(s, "700x120");
}

INSTANTIATE_TEST_SUITE_P(Backends, RaycastGpuGLTest, ::testing::ValuesIn(headlessBackends()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace ptvr
