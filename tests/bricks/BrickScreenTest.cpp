// Where a brick shows (bricks/BrickScreen.h), which bricks stay resident
// (bricks/BrickResidency.h), and the compositing of their images (core/ImageComposite.h).
#include <gtest/gtest.h>

#include <random>

#include "BrickChecks.h"
#include "bricks/BrickResidency.h"
#include "bricks/BrickScreen.h"
#include "core/ImageComposite.h"
#include "../common/TestScene.h"

namespace ptvr::bricks {
namespace {

// Pixel (x, y) of the point p, as the renderers' rays through pixel centres see it.
glm::dvec2 pixelOf(const Camera& camera, const glm::dvec3& p, int w, int h) {
  const glm::dvec4 c = camera.projectionMatrix(double(w) / double(h)) * camera.viewMatrix() * glm::dvec4(p, 1.0);
  return {(c.x / c.w + 1) * 0.5 * w, (1 - c.y / c.w) * 0.5 * h};
}

TEST(BrickScreen, TheRectHoldsEveryPointOfTheBox) {
  const TetMesh mesh = testing::benchGrid(6);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (bool parallel : {false, true}) {
    const Scene scene = test::turnedScene(mesh, 64, 35, 20, parallel);
    const glm::dvec3 lo(0.1, 0.2, 0.3), hi(0.4, 0.5, 0.9);
    const PixelRect r = screenRect(lo, hi, scene.camera, 64, 48);
    EXPECT_FALSE(r.empty());
    EXPECT_LT((r.x1 - r.x0) * (r.y1 - r.y0), 64 * 48) << "a small box covers part of the image";
    for (int i = 0; i < 1000; ++i) {
      const glm::dvec3 p = lo + (hi - lo) * glm::dvec3(u(rng), u(rng), u(rng));
      const glm::dvec2 px = pixelOf(scene.camera, p, 64, 48);
      if (px.x < 0 || px.y < 0 || px.x >= 64 || px.y >= 48) continue;
      EXPECT_GE(int(px.x), r.x0);
      EXPECT_LT(int(px.x), r.x1);
      EXPECT_GE(int(px.y), r.y0);
      EXPECT_LT(int(px.y), r.y1);
    }
  }
}

TEST(BrickScreen, ABoxAroundOrBesideTheEyeCoversTheImage) {
  Camera c;
  c.position = {0.5, 0.5, 0.5};
  c.focalPoint = {0.5, 0.5, -1};
  const PixelRect around = screenRect({0, 0, 0}, {1, 1, 1}, c, 32, 32);
  EXPECT_EQ(around.x1 - around.x0, 32);
  EXPECT_EQ(around.y1 - around.y0, 32);
  const PixelRect behind = screenRect({0, 0, 2}, {1, 1, 3}, c, 32, 32);  // wholly behind the eye
  EXPECT_EQ(behind.x1 - behind.x0, 32) << "conservative: the whole image";
  const PixelRect aside = screenRect({50, 0, -2}, {51, 1, -1}, c, 32, 32);  // far outside the view
  EXPECT_TRUE(aside.empty());
}

TEST(BrickResidency, ResidentBricksLeaveRoomForTheStreamingSlot) {
  auto mesh = std::make_shared<const TetMesh>(testing::benchGrid(10));
  const double whole = GpuFootprint::bytes(mesh->cellCount(), mesh->vertexCount());
  const Budget budget = makeBudget({std::nullopt, std::to_string(std::size_t(whole / 2))});
  const BrickPartition p = partitionMesh(mesh, budget);
  const Residency r = planResidency(p, budget);
  ASSERT_EQ(r.resident.size(), p.bricks.size());
  EXPECT_GE(r.streamed, 1u);
  EXPECT_LE(r.residentBytes + r.slotBytes, budget.resident);
  const Residency all = planResidency(p, makeBudget({std::size_t(1000), std::nullopt}));
  EXPECT_EQ(all.streamed, 0u) << "--brick-cells alone: every brick stays";
}

TEST(ImageComposite, FrontToBackEqualsBackToFront) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 1);
  auto layer = [&] {
    ImageRGBA im(5, 4);
    for (std::size_t i = 0; i < im.pixels.size(); i += 4) {
      const float a = u(rng);
      for (int k = 0; k < 3; ++k) im.pixels[i + std::size_t(k)] = a * u(rng);  // premultiplied
      im.pixels[i + 3] = a;
    }
    return im;
  };
  const ImageRGBA a = layer(), b = layer(), c = layer();  // a in front
  ImageRGBA frontToBack = a;
  compositeBehind(frontToBack, b, PixelRect::whole(5, 4));
  compositeBehind(frontToBack, c, PixelRect::whole(5, 4));
  ImageRGBA backToFront = b;  // b over c, then a over that
  compositeBehind(backToFront, c, PixelRect::whole(5, 4));
  ImageRGBA out = a;
  compositeBehind(out, backToFront, PixelRect::whole(5, 4));
  for (std::size_t i = 0; i < out.pixels.size(); ++i) EXPECT_NEAR(out.pixels[i], frontToBack.pixels[i], 1e-6f);
  // Outside the rect the front image stays as it was.
  ImageRGBA part = a;
  compositeBehind(part, b, {1, 1, 3, 2});
  EXPECT_EQ(part.at(0, 0)[3], a.at(0, 0)[3]);
  EXPECT_NE(part.at(1, 1)[3], a.at(1, 1)[3]);
  EXPECT_TRUE(allOpaque(part, {0, 0, 0, 0}, 0.5f)) << "an empty rect";
}

}  // namespace
}  // namespace ptvr::bricks
