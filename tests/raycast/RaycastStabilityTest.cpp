// The stability cases the hapt renderer passes (tests/stability/RenderStabilityGLTest.cpp,
// the same meshes and views from tests/stability/StabilityCases.h), through the raycast
// renderer: degenerate cells, the near plane and the camera in face planes, a cell split
// along many internal faces, two views 1e-6° apart on knife-edge grids. Early termination
// is off (maxOpacity 1) so that the comparisons see the walk alone. Every case measured
// float noise only (max ≤ 7e-7, mean ≤ 3e-8, no pixel where the walk and the reference
// disagree on coverage), so the bounds are kMax and kMean, about ten times that, far
// tighter than hapt's (0.05 and 2e-3: a rasteriser decides coverage differently). Each
// case's figures are printed ("RAYCAST ..."), and a failure writes the images under
// PTVR_TEST_OUTPUT/raycast/.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "TestRenders.h"

#include "image/ImageCompare.h"
#include "image/ImageIO.h"
#include "raycast/RaycastRenderer.h"
#include "reference/ReferenceRenderer.h"
#include "render/Counters.h"
#include "sort/testing/SyntheticMeshes.h"
#include "stability/StabilityCases.h"

namespace ptvr::stability {
namespace {

using test::raycast;
using test::reference;

constexpr double kMax = 1e-5, kMean = 1e-6;

double meanAbs(const ImageRGBA& a, const ImageRGBA& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) s += std::abs(double(a.pixels[i]) - b.pixels[i]);
  return s / double(a.pixels.size());
}

int nonFinite(const ImageRGBA& img) {
  int n = 0;
  for (const float v : img.pixels) n += std::isfinite(v) ? 0 : 1;
  return n;
}

::testing::AssertionResult agree(const std::string& name, const ImageRGBA& actual,
                                 const ImageRGBA& expected, double maxAbs, double mean) {
  const ImageDiff d = compareImages(actual, expected);
  const double m = meanAbs(actual, expected);
  std::printf("RAYCAST %-36s max %.2e mean %.2e nonfinite %d\n", name.c_str(), d.maxAbs, m,
              nonFinite(actual));
  if (d.maxAbs <= maxAbs && m <= mean && nonFinite(actual) == 0) return ::testing::AssertionSuccess();
  const auto dir = std::filesystem::path(PTVR_TEST_OUTPUT) / "raycast";
  std::filesystem::create_directories(dir);
  writeImage(actual, (dir / (name + "-actual.exr")).string());
  writeImage(expected, (dir / (name + "-expected.exr")).string());
  writeImage(diffImage(actual, expected, 10.0), (dir / (name + "-diff.png")).string());
  return ::testing::AssertionFailure()
         << name << ": max |diff| " << d.maxAbs << " (allowed " << maxAbs << ") at pixel ("
         << d.worstX << ", " << d.worstY << ") channel " << d.worstChannel << ", mean |diff| " << m
         << " (allowed " << mean << "), non-finite values " << nonFinite(actual) << "; images in "
         << dir.string();
}

TEST(RaycastStabilityTest, DegenerateCellsMatchReference) {
  for (const auto& c : degenerateCases()) {
    const Scene s = makeScene(c.mesh, c.view, constantTf(2.0));
    FrameStats stats;
    const ImageRGBA img = raycast(s, 1.f, &stats);
    for (const auto& [n, v] : stats.counters) {
      if (n == counter::kWalkStepLimits) {
        EXPECT_EQ(v, 0) << c.name;
      }
    }
    EXPECT_TRUE(agree("degenerate-" + c.name, img, reference(s), kMax, kMean));
  }
}

TEST(RaycastStabilityTest, NearPlaneAndCameraOnFacePlane) {
  const TetMesh mesh = stability::faceGrid();
  const Scene base = makeScene(mesh, {30, 20, false}, constantTf(2.0));
  for (const auto& [name, camera] : stability::awkwardCameras(base.camera)) {
    Scene s = base;
    s.camera = camera;
    EXPECT_TRUE(agree("camera-" + name, raycast(s), reference(s), kMax, kMean));
  }
}

TEST(RaycastStabilityTest, SplitMeshEqualsSingleCell) {
  MeshBuilder one, b8, b4;
  one.tet(kT0[0], kT0[1], kT0[2], kT0[3]);
  split8(b8, kT0, 2);  // 64 cells
  split4(b4, kT0, 3);  // 64 thin cells meeting at centroids
  const TetMesh single = one.build(), m8 = b8.build(), m4 = b4.build();
  for (const View& view : {View{30, 20, true}, View{30, 20, false}, View{0, 0, true}, View{45, 35.26438968, true}}) {
    const Scene s1 = makeScene(single, view, constantTf(3.0), 64);
    const ImageRGBA want = raycast(s1);
    for (const auto* m : {&m8, &m4}) {
      Scene s = s1;
      s.mesh = m;
      const std::string name = std::string("crack-") + (m == &m8 ? "1to8x2" : "centroid1to4x3") + "-az" +
                               std::to_string(int(view.azimuth)) + (view.parallel ? "-ortho" : "-persp");
      EXPECT_TRUE(agree(name, raycast(s), want, kMax, kMean));
    }
  }
}

TEST(RaycastStabilityTest, NoPoppingBetweenNearbyViews) {
  const TetMesh grid = ptvr::testing::kuhnGrid(4, 4, 4, 0.25);
  const TransferFunction tf({{0, {1, 0, 0}, 0.5}, {1, {0, 0, 1}, 4}});
  for (const View& v : {View{0, 0, true}, View{0, 0, false}, View{45, 35.26438968, true}, View{90, 0, true}}) {
    View w = v;
    w.azimuth += 1e-6;
    w.elevation += 1e-6;
    const Scene sa = makeScene(grid, v, tf, 64), sb = makeScene(grid, w, tf, 64);
    const ImageRGBA a = raycast(sa), b = raycast(sb);
    const std::string name = "popping-az" + std::to_string(int(v.azimuth)) + (v.parallel ? "-ortho" : "-persp");
    EXPECT_TRUE(agree(name, b, a, kMax, kMean));
    EXPECT_TRUE(agree(name + "-vs-reference", a, reference(sa), kMax, kMean));
  }
}

}  // namespace
}  // namespace ptvr::stability
