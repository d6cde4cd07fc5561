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
#include "BrickedImages.h"
#include "bricks/BrickPartition.h"
#include "core/Camera.h"
#include "core/ImageComposite.h"
#include "io/MeshReader.h"
#include "reference/ReferenceRenderer.h"
#include "../common/TestScene.h"

namespace ptvr::bricks {
namespace {

constexpr int kSize = 96;

void expectBricksRenderTheMesh(std::shared_ptr<const TetMesh> mesh, std::size_t brickCells,
                               const std::string& name) {
  const BrickPartition p = partitionMesh(mesh, makeBudget({brickCells, std::nullopt}));
  ASSERT_GE(p.bricks.size(), 6u) << name;
  std::printf("%s: %zu bricks, %zu of %zu cells cut, %zu cells added\n", name.c_str(), p.bricks.size(),
              p.stats.cutCells, mesh->cellCount(), p.stats.cellsAdded());
  ReferenceRenderer renderer;
  for (bool parallel : {false, true}) {
    Scene scene = test::turnedScene(*mesh, kSize, 30, 25, parallel);
    scene.tf = test::peakedTf(*mesh);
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
    test::expectBrickedEqualsWhole(whole, bricked, name + (parallel ? "_parallel" : "_perspective"), 0.05);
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
