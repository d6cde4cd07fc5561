// The raycast renderer in its default settings (early termination at 0.999 included)
// against the exact reference on real meshes, with the bounds: RMSE ≤ 0.002 and
// max ≤ 3/255 over premultiplied RGBA. post.vtk is bundled; Oxygen Post (re-entering,
// 513k cells) and SPX are read from the shared meshes and skipped where absent. Small
// images keep the reference quick; the figures of each case are printed. Failures write
// the actual, expected and diff images under PTVR_TEST_OUTPUT/raycast/.
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "image/ImageCompare.h"
#include "image/ImageIO.h"
#include "raycast/RaycastRenderer.h"
#include "reference/ReferenceRenderer.h"
#include "render/Counters.h"
#include "scene/ViewOptions.h"

namespace ptvr {
namespace {

constexpr double kMaxRmse = 0.002, kMaxAbs = 3.0 / 255.0;

struct Case {
  std::string name, path, qFile, array;
  double azimuth, elevation;
  int size;
};

double counterOf(const FrameStats& stats, const char* name) {
  for (const auto& [n, v] : stats.counters)
    if (n == name) return v;
  return -1;
}

void writeFailure(const std::string& name, const ImageRGBA& actual, const ImageRGBA& expected) {
  const auto dir = std::filesystem::path(PTVR_TEST_OUTPUT) / "raycast";
  std::filesystem::create_directories(dir);
  writeImage(actual, (dir / (name + "-actual.exr")).string());
  writeImage(expected, (dir / (name + "-expected.exr")).string());
  writeImage(diffImage(actual, expected, 10.0), (dir / (name + "-diff.png")).string());
}

void expectDefaultMatchesReference(const Case& c) {
  if (!std::filesystem::exists(c.path)) GTEST_SKIP() << c.path << " not found";
  scene::ViewOptions view;
  view.mesh.path = c.path;
  view.mesh.qFile = c.qFile;
  view.mesh.array = c.array;
  view.camera.azimuth = c.azimuth;
  view.camera.elevation = c.elevation;
  view.size = std::to_string(c.size) + "," + std::to_string(c.size);
  const TetMesh mesh = scene::loadMesh(view.mesh, scene::ArraysNeeded::Mapped);
  const Scene s = scene::makeScene(mesh, view);
  RendererOptions options;
  options.threads = 2;
  FrameStats rayStats, refStats;
  const ImageRGBA got = RaycastRenderer(raycastConfig(options)).render(s, rayStats);
  const ImageRGBA want = ReferenceRenderer(options).render(s, refStats);
  const ImageDiff d = compareImages(got, want);
  std::printf("RAYCAST %s %dx%d: rmse %.3g max %.3g at (%d, %d); steps per ray %.1f, "
              "re-entries %.0f, terminated %.0f of %.0f rays\n",
              c.name.c_str(), c.size, c.size, d.rmse, d.maxAbs, d.worstX, d.worstY,
              counterOf(rayStats, counter::kStepsPerRay), counterOf(rayStats, counter::kBoundaryReentries),
              counterOf(rayStats, counter::kTerminatedRays), counterOf(rayStats, counter::kRays));
  EXPECT_EQ(counterOf(rayStats, counter::kWalkStepLimits), 0) << c.name;
  const bool ok = d.rmse <= kMaxRmse && d.maxAbs <= kMaxAbs;
  if (!ok) writeFailure("real-" + c.name, got, want);
  EXPECT_TRUE(ok) << c.name << ": rmse " << d.rmse << " (allowed " << kMaxRmse << "), max "
                  << d.maxAbs << " (allowed " << kMaxAbs << ") at pixel (" << d.worstX << ", "
                  << d.worstY << ") channel " << d.worstChannel;
}

const std::string kShared = PTVR_SHARED_MESHES;

TEST(RaycastRealMeshTest, PostMatchesReference) {
  expectDefaultMatchesReference({"post", PTVR_SOURCE_DIR "/meshes/post.vtk", "", "", 30, 25, 96});
  expectDefaultMatchesReference({"post-side", PTVR_SOURCE_DIR "/meshes/post.vtk", "", "", 0, 80, 96});
}

TEST(RaycastRealMeshTest, OxygenPostMatchesReference) {
  expectDefaultMatchesReference({"oxygen-post", kShared + "/oxygen-post/postxyz.bin",
                                 kShared + "/oxygen-post/postq.bin", "StagnationEnergy", 30, 30, 64});
}

TEST(RaycastRealMeshTest, SpxMatchesReference) {
  expectDefaultMatchesReference({"spx", kShared + "/spx/spx.inp", "", "", 40, 25, 64});
}

}  // namespace
}  // namespace ptvr
