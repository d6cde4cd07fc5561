// The bricked frame as every front end gets it: RendererRegistry::create() with
// RendererOptions::bricks wraps the renderer in a BrickedRenderer. Its image equals the
// same renderer's unbricked image within float noise (RMSE ≤ 1e-5, issue #18) for the
// exact reference, raycast (with and without early termination) and hapt's exact mode;
// perspective, parallel and from inside the mesh; resident or streamed; after a new time
// step; from a brick cache on disk, bit for bit as from memory. Counters say what it did.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "BrickChecks.h"
#include "BrickedImages.h"
#include "bricks/BrickCache.h"
#include "core/Camera.h"
#include "io/MeshReader.h"
#include "render/BrickedRenderer.h"
#include "render/Counters.h"
#include "render/Renderer.h"
#include "renderers/Builtin.h"
#include "sort/Sorter.h"
#include "../common/Scratch.h"
#include "../common/TestScene.h"

namespace ptvr {
namespace {

constexpr int kSize = 96;

struct Mode {
  std::string renderer;
  ParamValues params;
  std::string label;
  std::string sorter;
};

std::vector<Mode> modes() {
  return {{"reference", {}, "reference"},
          {"raycast", {}, "raycast"},
          {"raycast", {{"max-opacity", "1"}}, "raycast_no_termination"},
          // MPVONC: an exact order on these acyclic meshes, so that the two images differ by
          // float noise and not by the radix sort's violations (which bricks change)
          {"hapt", {{"interp", "exact"}, {"integrate", "ppi"}}, "hapt_exact", "mpvonc"}};
}

std::unique_ptr<Renderer> make(const Mode& mode, bricks::BudgetOptions budget = {}) {
  registerBuiltinRenderers();
  RendererOptions o;
  o.params = mode.params;
  o.sorter = mode.sorter;
  o.bricks = std::move(budget);
  return RendererRegistry::instance().create(mode.renderer, o);
}

bricks::BudgetOptions cells(std::size_t n) { return {n, std::nullopt}; }

void expectSame(const ImageRGBA& whole, const ImageRGBA& bricked, const std::string& what) {
  test::expectBrickedEqualsWhole(whole, bricked, what, 0.02);
}

// Each mode draws `scene` whole and in bricks of `brickCells` (at least `minBricks`).
void expectBricksDrawTheMesh(Scene scene, bricks::BudgetOptions budget, const std::string& name,
                             std::size_t minBricks = 4) {
  for (const Mode& mode : modes()) {
    FrameStats wholeStats, brickStats;
    const ImageRGBA whole = make(mode)->render(scene, wholeStats);
    auto bricked = make(mode, budget);
    const ImageRGBA image = bricked->render(scene, brickStats);
    EXPECT_EQ(bricked->name(), mode.renderer);
    EXPECT_GE(brickStats.counter(counter::kBricks), double(minBricks)) << name;
    EXPECT_GE(brickStats.counter(counter::kBricksDrawn), 1) << name;
    expectSame(whole, image, name + "_" + mode.label);
  }
}

std::shared_ptr<const TetMesh> postMesh() {
  static auto mesh = std::make_shared<const TetMesh>(readMesh(std::string(PTVR_SOURCE_DIR) + "/meshes/post.vtk"));
  return mesh;
}

TEST(BrickedRendererGL, PostInPerspectiveAndParallel) {
  const TetMesh& mesh = *postMesh();
  for (bool parallel : {false, true}) {
    Scene scene = test::turnedScene(mesh, kSize, 30, 25, parallel);
    scene.tf = test::peakedTf(mesh);
    expectBricksDrawTheMesh(scene, cells(mesh.cellCount() / 8), parallel ? "post_parallel" : "post");
  }
}

TEST(BrickedRendererGL, TheTurnedGridIsClippedEverywhere) {
  const TetMesh mesh = test::turnedGrid(10);
  Scene scene = test::turnedScene(mesh, kSize, -40, 35);
  scene.tf = test::peakedTf(mesh);
  expectBricksDrawTheMesh(scene, cells(mesh.cellCount() / 6), "turned_grid");
}

TEST(BrickedRendererGL, TheEyeInsideTheMesh) {
  const TetMesh mesh = testing::benchGrid(12);
  Scene scene = test::turnedScene(mesh, kSize, 20, 10);
  const Bounds& b = mesh.bounds();
  // The eye a little off the centre, looking across the grid: bricks around it, beside it
  // (their boxes reach behind the eye plane) and ahead.
  scene.camera.position = b.center() + glm::dvec3(0.05, -0.03, 0.02) * b.radius();
  scene.camera.focalPoint = scene.camera.position + glm::dvec3(1, 0.3, 0.2);
  scene.camera.viewUp = {0, 0, 1};
  scene.camera.orthogonalizeViewUp();
  scene.camera.nearClip = 1e-3 * b.radius();
  scene.camera.farClip = 4 * b.radius();
  scene.camera.viewAngle = 70;
  scene.tf = test::peakedTf(mesh, 0.3);
  expectBricksDrawTheMesh(scene, cells(mesh.cellCount() / 8), "eye_inside");
}

TEST(BrickedRendererGL, StreamedBricksDrawTheSameImageEveryFrame) {
  const TetMesh& mesh = *postMesh();
  Scene scene = test::turnedScene(mesh, kSize, 30, 25);
  scene.tf = test::peakedTf(mesh);
  const double whole = bricks::GpuFootprint::bytes(mesh.cellCount(), mesh.vertexCount());
  // Resident room for about half the mesh: bricks of a quarter, one stays, the rest stream.
  const bricks::BudgetOptions budget{std::nullopt, std::to_string(std::size_t(whole / 2))};
  for (const Mode& mode : modes()) {
    if (mode.label == "raycast_no_termination") continue;
    FrameStats wholeStats;
    const ImageRGBA reference = make(mode)->render(scene, wholeStats);
    auto bricked = make(mode, budget);
    for (int frame = 0; frame < 2; ++frame) {
      FrameStats stats;
      const ImageRGBA image = bricked->render(scene, stats);
      EXPECT_GE(stats.counter(counter::kBricksStreamed), 1) << mode.label;
      EXPECT_GT(stats.counter(counter::kBytesStreamed), 0) << mode.label;
      EXPECT_LE(stats.counter(counter::kBytesResident), whole / 2) << mode.label;
      bool partitioned = false;
      for (const auto& [phase, seconds] : stats.phases) partitioned |= phase == "bricks";
      EXPECT_EQ(partitioned, frame == 0) << "the partition is made on the first frame only";
      expectSame(reference, image, "streamed_" + mode.label + "_frame" + std::to_string(frame));
    }
  }
}

TEST(BrickedRendererGL, ANewTimeStepIsDrawnFromItsOwnValues) {
  TetMesh mesh = testing::benchGrid(10);
  Scene scene = test::turnedScene(mesh, kSize, 30, 25);
  scene.tf = test::peakedTf(mesh);
  const Mode mode{"raycast", {}, "raycast"};
  auto bricked = make(mode, cells(mesh.cellCount() / 4));
  FrameStats first;
  (void)bricked->render(scene, first);
  // Another step in place: the values change, the geometry does not.
  std::vector<float>& values = mesh.arrays[0].values;
  for (std::size_t v = 0; v < values.size(); ++v) values[v] = 1.0f - values[v] * 0.8f;
  ++mesh.arrays[0].revision;
  FrameStats wholeStats, stats;
  const ImageRGBA whole = make(mode)->render(scene, wholeStats);
  expectSame(whole, bricked->render(scene, stats), "time_step");
}

TEST(BrickedRendererGL, AMeshWithinTheBudgetIsDrawnWhole) {
  const TetMesh& mesh = *postMesh();
  Scene scene = test::turnedScene(mesh, kSize, 30, 25);
  scene.tf = test::peakedTf(mesh);
  const Mode mode{"raycast", {}, "raycast"};
  FrameStats plainStats, stats;
  const ImageRGBA plain = make(mode)->render(scene, plainStats);
  auto bricked = make(mode, cells(mesh.cellCount()));
  const ImageRGBA image = bricked->render(scene, stats);
  EXPECT_EQ(plain.pixels, image.pixels) << "one brick: the renderer on the mesh itself";
  EXPECT_EQ(stats.counter(counter::kBricks), 1);
  const auto* p = dynamic_cast<BrickedRenderer*>(bricked.get());
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->partition()->bricks[0].mesh.get(), &mesh) << "not a copy";
}

TEST(BrickedRendererGL, BricksBehindOpaquePixelsAreLeftOut) {
  const TetMesh mesh = testing::benchGrid(12);
  Scene scene = test::turnedScene(mesh, kSize, 0, 0);
  const ScalarRange r = mesh.range(0);
  scene.tf = TransferFunction({{r.lo, {1, 0.5, 0}, 50}, {r.hi, {0, 0.5, 1}, 50}}, 0.01);
  const Mode mode{"reference", {}, "reference"};
  FrameStats wholeStats, stats;
  const ImageRGBA whole = make(mode)->render(scene, wholeStats);
  const ImageRGBA image = make(mode, cells(mesh.cellCount() / 16))->render(scene, stats);
  EXPECT_GE(stats.counter(counter::kBricksHidden), 1);
  const ImageDiff d = compareImages(whole, image);
  EXPECT_LE(d.maxAbs, 1.0 - BrickedRenderer::kHiddenAlpha) << "what a hidden brick could add";
}

// Cutting adds no visibility violation inside a brick: MPVONC's order, exact on the whole
// mesh, stays exact on every brick (cut cells are convex pieces, face-conforming).
TEST(BrickedRendererGL, CuttingAddsNoViolationInsideABrick) {
  const auto mesh = postMesh();
  const Scene scene = test::turnedScene(*mesh, kSize, 30, 25);
  const auto whole = countSorterViolations("mpvonc", *mesh, sortViewFrom(scene.camera));
  ASSERT_TRUE(whole);
  ASSERT_EQ(whole->faces, 0u);
  const bricks::BrickPartition p = bricks::partitionMesh(mesh, bricks::makeBudget(cells(mesh->cellCount() / 8)));
  ASSERT_GE(p.bricks.size(), 8u);
  std::size_t radixWhole = countSorterViolations("radix", *mesh, sortViewFrom(scene.camera))->faces, radix = 0;
  for (const bricks::Brick& b : p.bricks) {
    EXPECT_EQ(countSorterViolations("mpvonc", *b.mesh, sortViewFrom(scene.camera))->faces, 0u) << b.mesh->sourcePath;
    radix += countSorterViolations("radix", *b.mesh, sortViewFrom(scene.camera))->faces;
  }
  std::printf("radix violations: %zu whole, %zu over the bricks\n", radixWhole, radix);
}

// Bricks on disk (Scene::bricks from a brick cache, no mesh in the scene) are drawn as the
// same bricks held in memory are, bit for bit, resident or streamed through the reader
// thread, frame after frame.
TEST(BrickedRendererGL, BricksFromTheCacheDrawWhatBricksInMemoryDraw) {
  const auto mesh = postMesh();
  Scene scene = test::turnedScene(*mesh, kSize, 30, 25);
  scene.tf = test::peakedTf(*mesh);
  const double whole = bricks::GpuFootprint::bytes(mesh->cellCount(), mesh->vertexCount());
  const bricks::BudgetOptions budget{std::nullopt, std::to_string(std::size_t(whole / 2))};
  const std::string dir = (test::scratchDirFor("bricks") / "post.bricks").string();
  bricks::CacheKey key;
  key.source = {"/data/post.vtk", 1, 2};
  key.budget = budget;
  bricks::writeBrickCache(bricks::partitionMesh(mesh, bricks::makeBudget(budget)), summarize(*mesh), key, dir);
  const bricks::BrickCache::Opened opened = bricks::BrickCache::open(dir, key, "");
  ASSERT_TRUE(opened.cache) << opened.whyNot;
  Scene fromDisk = scene;
  fromDisk.mesh = nullptr;
  fromDisk.bricks = opened.partition;
  for (const Mode& mode : modes()) {
    if (mode.label == "raycast_no_termination") continue;
    FrameStats memoryStats;
    const ImageRGBA inMemory = make(mode, budget)->render(scene, memoryStats);
    auto bricked = make(mode, budget);
    for (int frame = 0; frame < 2; ++frame) {
      FrameStats stats;
      const ImageRGBA image = bricked->render(fromDisk, stats);
      EXPECT_EQ(stats.counter(counter::kBricks), memoryStats.counter(counter::kBricks)) << mode.label;
      EXPECT_GE(stats.counter(counter::kBricksStreamed), 1) << mode.label;
      EXPECT_GT(stats.counter(counter::kBytesRead), 0) << mode.label << ": streamed bricks are read every frame";
      EXPECT_EQ(image.pixels, inMemory.pixels) << mode.label << " frame " << frame << ": not bit for bit";
    }
  }
}

}  // namespace
}  // namespace ptvr
