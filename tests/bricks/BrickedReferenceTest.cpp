// The end-to-end check of the bricks: the exact reference renderer draws each brick alone
// into premultiplied float RGBA, the images are composited "over" in the view's
// back-to-front brick order, and the result equals the unbricked image within float noise
// (RMSE ≤ 1e-5, issue #18), perspective and parallel, on meshes/post.vtk (curvilinear:
// many cells clipped), the bench grid (split at its vertex planes) and the bench grid
// turned off the axes (clipped everywhere). A transfer function with a narrow peak makes a
// segment that a cut moved or a field that a new vertex changed show.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "BrickChecks.h"
#include "bricks/BrickPartition.h"
#include "core/Camera.h"
#include "core/ImageComposite.h"
#include "image/ImageCompare.h"
#include "image/ImageIO.h"
#include "io/MeshReader.h"
#include "reference/ReferenceRenderer.h"
#include "../common/TestScene.h"

namespace ptvr::bricks {
namespace {

// The bound of the issue: float noise of the compositing.
constexpr double kMaxRmse = 1e-5;
constexpr int kSize = 96;

// A ramp with a narrow opacity peak at the middle of the range.
TransferFunction peakedTf(const TetMesh& m) {
  const ScalarRange r = m.range(0);
  const double w = r.hi - r.lo, mid = r.lo + 0.55 * w;
  const Bounds& b = m.bounds();
  const double unit = 2 * b.radius() / std::cbrt(double(m.cellCount()));
  return TransferFunction({{r.lo, {0, 0, 1}, 0.05},
                           {mid - 0.03 * w, {0, 1, 0}, 0.05},
                           {mid, {1, 1, 0}, 2.0},
                           {mid + 0.03 * w, {1, 0, 0}, 0.1},
                           {r.hi, {1, 0, 0}, 0.3}},
                          unit);
}

void expectBricksRenderTheMesh(std::shared_ptr<const TetMesh> mesh, std::size_t brickCells,
                               const std::string& name) {
  const BrickPartition p = partitionMesh(mesh, makeBudget({brickCells, std::nullopt}));
  ASSERT_GE(p.bricks.size(), 6u) << name;
  std::printf("%s: %zu bricks, %zu of %zu cells cut, %zu cells added\n", name.c_str(), p.bricks.size(),
              p.stats.cutCells, mesh->cellCount(), p.stats.cellsAdded());
  ReferenceRenderer renderer;
  for (bool parallel : {false, true}) {
    Scene scene = test::turnedScene(*mesh, kSize, 30, 25, parallel);
    scene.tf = peakedTf(*mesh);
    FrameStats stats;
    const ImageRGBA whole = renderer.render(scene, stats);
    // Back to front: each brick's image goes over what lies behind it.
    ImageRGBA bricked(kSize, kSize);
    for (std::size_t b : p.backToFront(scene.camera)) {
      scene.mesh = p.bricks[b].mesh.get();
      ImageRGBA front = renderer.render(scene, stats);
      compositeBehind(front, bricked, PixelRect::whole(kSize, kSize));
      bricked = std::move(front);
    }
    const ImageDiff d = compareImages(whole, bricked);
    std::printf("%s %s: RMSE %.3g, max %.3g\n", name.c_str(), parallel ? "parallel" : "perspective", d.rmse,
                d.maxAbs);
    double alpha = 0;
    for (std::size_t i = 3; i < whole.pixels.size(); i += 4) alpha += whole.pixels[i];
    EXPECT_GT(alpha / double(kSize * kSize), 0.05) << name << ": the image shows something";
    EXPECT_LE(d.rmse, kMaxRmse) << name << (parallel ? " parallel" : " perspective") << ": max "
                                << d.maxAbs << " at " << d.worstX << "," << d.worstY;
    if (d.rmse > kMaxRmse) {
      const std::string base = std::string(PTVR_TEST_OUTPUT) + "/bricks_" + name + (parallel ? "_parallel" : "");
      writeImage(whole, base + "_whole.png");
      writeImage(bricked, base + "_bricked.png");
      writeImage(diffImage(whole, bricked, 100), base + "_diff.png");
    }
  }
}

TEST(BrickedReference, PostEqualsTheUnbrickedImage) {
  auto mesh = std::make_shared<const TetMesh>(readMesh(std::string(PTVR_SOURCE_DIR) + "/meshes/post.vtk"));
  expectBricksRenderTheMesh(mesh, mesh->cellCount() / 8, "post");
}

TEST(BrickedReference, TheBenchGridEqualsTheUnbrickedImage) {
  auto mesh = std::make_shared<const TetMesh>(testing::benchGrid(14));
  expectBricksRenderTheMesh(mesh, mesh->cellCount() / 8, "grid");
}

TEST(BrickedReference, TheTurnedGridEqualsTheUnbrickedImage) {
  auto mesh = std::make_shared<const TetMesh>(test::turnedGrid(12));
  expectBricksRenderTheMesh(mesh, mesh->cellCount() / 4, "turned_grid");
}

}  // namespace
}  // namespace ptvr::bricks
