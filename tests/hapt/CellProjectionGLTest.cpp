// "--projection compute|cpu" against "--projection gs" (hapt/CellProjection.h): the
// compute pass runs the geometry stage's own code (shaders/hapt_cell.glsl), so its images
// must equal the geometry shader's bit for bit; the CPU projection rounds differently
// (inversesqrt, inverse, fused multiply-adds) and must agree within a stated bound.
// Perspective and parallel, the camera inside the mesh (near-clipped cells), iso-surfaces
// lit and unlit, culling, and orders that cross chunk boundaries.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "gl/Context.h"
#include "hapt/HaptParams.h"
#include "hapt/HaptRenderer.h"
#include "render/Counters.h"
#include "sort/testing/SyntheticMeshes.h"
#include "../common/StatsChecks.h"
#include "../common/TestScene.h"

namespace ptvr {
namespace {

using test::hasNote;

// A Kuhn block of n³ cells with s = distance from an off-centre point.
TetMesh block(int n) {
  TetMesh m = ptvr::testing::kuhnGrid(n, n, n, 1.0 / double(n));
  PointArray a{"r", {}};
  for (std::size_t v = 0; v < m.vertexCount(); ++v)
    a.values.push_back(float(glm::length(m.worldPosition(std::uint32_t(v)) - glm::dvec3(0.3, 0.6, 0.4))));
  m.arrays = {a};
  return m;
}

TransferFunction peaks() {
  return TransferFunction({{0.0, {1, 0, 0}, 0.0}, {0.3, {1, 1, 0}, 4.0}, {0.35, {0, 1, 0}, 0.2},
                           {0.6, {0, 0, 1}, 2.0}, {0.9, {1, 1, 1}, 0.5}},
                          1.0);
}

struct Diff {
  double maxAbs = 0, rmse = 0, sum = 0;
};

Diff diff(const ImageRGBA& a, const ImageRGBA& b) {
  Diff d;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const double e = std::abs(double(a.pixels[i]) - double(b.pixels[i]));
    d.maxAbs = std::max(d.maxAbs, e);
    d.rmse += e * e;
    d.sum += double(b.pixels[i]);
  }
  d.rmse = std::sqrt(d.rmse / double(a.pixels.size()));
  return d;
}

class CellProjectionGLTest : public ::testing::TestWithParam<std::string> {};

// Renders `scene` with every projection; compute must equal gs exactly, cpu within
// `cpuMaxAbs` (max) and 1e-4 (RMSE).
void expectProjectionsAgree(const Scene& scene, HaptConfig config, const std::string& what,
                            double cpuMaxAbs = 2e-3) {
  config.projection = HaptProjection::Gs;
  FrameStats gsStats;
  const ImageRGBA gs = HaptRenderer(config).render(scene, gsStats);
  for (const HaptProjection p : {HaptProjection::Compute, HaptProjection::Cpu}) {
    config.projection = p;
    FrameStats stats;
    const ImageRGBA img = HaptRenderer(config).render(scene, stats);
    const Diff d = diff(img, gs);
    std::printf("%s, projection %s vs gs: max abs %.3g, rmse %.3g\n", what.c_str(),
                valueName(p).data(), d.maxAbs, d.rmse);
    EXPECT_GT(d.sum, 1.0) << what;  // not an empty image
    EXPECT_TRUE(hasNote(stats, "projection " + std::string(valueName(p)))) << what;
    bool timed = false;
    for (const auto& [name, seconds] : stats.phases) timed = timed || name == "project";
    EXPECT_TRUE(timed) << what;
    if (p == HaptProjection::Compute) {
      EXPECT_EQ(d.maxAbs, 0.0) << what;
    } else {
      EXPECT_LE(d.maxAbs, cpuMaxAbs) << what;
      EXPECT_LE(d.rmse, 1e-4) << what;
    }
  }
}

TEST_P(CellProjectionGLTest, PerspectiveAndParallelMatchTheGeometryStage) {
  const TetMesh mesh = block(7);
  for (const bool parallel : {false, true}) {
    Scene scene = test::turnedScene(mesh, 64, 35, 25, parallel);
    scene.tf = peaks();
    expectProjectionsAgree(scene, {.backend = GetParam()}, parallel ? "parallel" : "perspective");
  }
}

// Several chunks (7 cells each, two record buffers in turn) draw what one draw does.
TEST_P(CellProjectionGLTest, ChunksKeepTheOrder) {
  const TetMesh mesh = block(4);
  Scene scene = test::turnedScene(mesh, 64, -20, 40);
  scene.tf = peaks();
  expectProjectionsAgree(scene, {.backend = GetParam(), .cull = false, .projectionChunkCells = 7},
                         "chunks of 7");
}

// Cells around the eye take the near-clipped rectangle; those crossing the near plane too.
TEST_P(CellProjectionGLTest, CameraInsideTheMesh) {
  const TetMesh mesh = block(6);
  Scene scene = test::turnedScene(mesh, 80, 0, 0);
  scene.tf = peaks();
  test::eyeInsideTheUnitCube(scene.camera);
  expectProjectionsAgree(scene, {.backend = GetParam()}, "camera inside");
}

TEST_P(CellProjectionGLTest, IsoSurfacesLitAndUnlit) {
  const TetMesh mesh = block(5);
  for (const bool lit : {true, false}) {
    Scene scene = test::turnedScene(mesh, 64, 50, -15);
    scene.tf = peaks();
    scene.isoSurfaces = {IsoSurface{0.45, {1.0, 0.5, 0.2}, 0.6}, IsoSurface{0.7, {0.2, 0.5, 1.0}, 0.4}};
    if (!lit) scene.light.diffuse = scene.light.specular = 0.0;
    expectProjectionsAgree(scene, {.backend = GetParam()}, lit ? "iso lit" : "iso unlit");
  }
}

// The record draw's profiling variants (HaptConfig::recordFetch, indexedCorners): the
// cell's flat data read from its record or passed as varyings, the corners indexed or
// drawn as six vertices: each must give the geometry stage's image bit for bit, with the
// lit iso-surfaces' gradients (the longest records) too.
TEST_P(CellProjectionGLTest, RecordDrawVariantsGiveTheSameImage) {
  const TetMesh mesh = block(5);
  Scene scene = test::turnedScene(mesh, 64, 30, 20);
  scene.tf = peaks();
  scene.isoSurfaces = {IsoSurface{0.45, {1.0, 0.5, 0.2}, 0.6}};
  FrameStats gsStats;
  const ImageRGBA gs = HaptRenderer({.backend = GetParam()}).render(scene, gsStats);
  for (const bool fetch : {true, false})
    for (const bool indexed : {true, false}) {
      FrameStats stats;
      const ImageRGBA img = HaptRenderer({.backend = GetParam(), .projection = HaptProjection::Compute,
                                          .recordFetch = fetch, .indexedCorners = indexed})
                                .render(scene, stats);
      const Diff d = diff(img, gs);
      EXPECT_GT(d.sum, 1.0);
      EXPECT_EQ(d.maxAbs, 0.0) << (fetch ? "fetch" : "varyings") << (indexed ? " indexed" : " unindexed");
    }
}

TEST(CellProjectionParams, FanInterpolationIsRefused) {
  RendererOptions options;
  options.params = {{"interp", "hapt"}, {"projection", "compute"}};
  try {
    haptConfig(options);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("--interp exact"), std::string::npos) << e.what();
  }
  options.params = {{"projection", "cpu"}};
  EXPECT_EQ(haptConfig(options).projection, HaptProjection::Cpu);
}

INSTANTIATE_TEST_SUITE_P(Backends, CellProjectionGLTest, ::testing::ValuesIn(headlessBackends()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace ptvr
