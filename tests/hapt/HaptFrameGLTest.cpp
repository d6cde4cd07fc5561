// The HAPT renderer's frame beyond the image of one draw (split from HaptRendererGLTest):
// the sorters (names, GPU-resident bitonic, preparation once per mesh, the order reused
// while the view stays), culling leaving the image and MPVONC's order unchanged, texture
// buffers against storage buffers, a fully transparent scene, options, and EGL against
// OSMesa.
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

const bool kGlSorters = (registerGlSorters(), true);  // "bitonic", as the front ends have it

using hapt_test::cubeBlock;
using hapt_test::makeScene;
using test::counter;
using test::hasNote;

class HaptFrameGLTest : public ::testing::TestWithParam<std::string> {};

TEST_P(HaptFrameGLTest, UnknownSorterListsValidNames) {
  try {
    HaptRenderer renderer({.backend = GetParam(), .sorter = "nope"});
    FAIL() << "expected an Error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("nope"), std::string::npos) << e.what();
  }
}


// bitonic's order stays on the GPU and the draw reads it there; std's is uploaded. Both
// sort the same centroid keys, which are well apart in this view (bitonic's are float,
// std's double-then-float), so the orders and hence the images agree.
TEST_P(HaptFrameGLTest, GpuResidentBitonicMatchesStd) {
  TetMesh mesh = cubeBlock(4, {1e6, -2e6, 5e5});
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
    const glm::dvec3 p = glm::dvec3(mesh.positions[v]) + 0.5;  // the block's unit cube
    mesh.arrays[0].values[v] = float(0.6 * p.x + 0.3 * p.y + 0.1 * p.z);
  }
  Scene scene = makeScene(mesh, false, 1.0, {1, 1, 1});
  scene.tf = TransferFunction(
      {{0.0, {0, 0, 1}, 0.0}, {0.3, {0, 1, 0}, 2.5}, {0.5, {1, 1, 0}, 8.0}, {1.0, {1, 0, 0}, 1.5}},
      1.0);
  for (bool parallel : {false, true}) {
    scene.camera.parallel = parallel;
    FrameStats stdStats, gpuStats;
    const ImageRGBA want = HaptRenderer({.backend = GetParam(), .sorter = "std"}).render(scene, stdStats);
    const ImageRGBA got =
        HaptRenderer({.backend = GetParam(), .sorter = "bitonic"}).render(scene, gpuStats);
    double maxAbs = 0, sum = 0;
    for (std::size_t i = 0; i < got.pixels.size(); ++i) {
      const double d = std::abs(double(got.pixels[i]) - double(want.pixels[i]));
      maxAbs = std::max(maxAbs, d);
      sum += double(want.pixels[i]);
    }
    std::printf("bitonic (GPU-resident) vs std (%s, %s): max abs %.2e\n", GetParam().c_str(),
                parallel ? "ortho" : "perspective", maxAbs);
    EXPECT_GT(sum, 1.0);  // the image is not empty
    EXPECT_LE(maxAbs, 1e-6);

    EXPECT_TRUE(hasNote(gpuStats, "order stays on the GPU"));
    EXPECT_EQ(counter(gpuStats, counter::kOrderBytesUploaded), 0.0);
    // No readback inside the sort phase: the sorter reports none.
    EXPECT_TRUE(hasNote(gpuStats, "readback 0.000 ms"));
    EXPECT_FALSE(hasNote(stdStats, "order stays on the GPU"));
    EXPECT_EQ(counter(stdStats, counter::kOrderBytesUploaded), double(mesh.cellCount() * 4));
  }
}

// The sorter is made once per renderer and prepared once per mesh, not per frame.
TEST_P(HaptFrameGLTest, SorterIsPreparedOncePerMesh) {
  const TetMesh a = cubeBlock(2, {0, 0, 0}), b = cubeBlock(3, {0, 0, 0});
  for (const std::string sorter : {"std", "bitonic"}) {
    HaptRenderer renderer({.backend = GetParam(), .sorter = sorter});
    auto frame = [&](const TetMesh& mesh, double azimuth) {
      Scene scene = makeScene(mesh, false, 1.0, {1, 1, 1});
      scene.width = scene.height = 16;
      scene.camera.azimuth(azimuth);
      FrameStats stats;
      renderer.render(scene, stats);
      return counter(stats, counter::kSorterPrepares);
    };
    EXPECT_EQ(frame(a, 0), 1.0) << sorter;
    EXPECT_EQ(frame(a, 10), 0.0) << sorter;
    EXPECT_EQ(frame(a, 20), 0.0) << sorter;
    EXPECT_EQ(frame(b, 0), 1.0) << sorter;
    EXPECT_EQ(frame(b, 5), 0.0) << sorter;
  }
}

double maxAbsDiff(const ImageRGBA& a, const ImageRGBA& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    d = std::max(d, std::abs(double(a.pixels[i]) - double(b.pixels[i])));
  return d;
}

// A 6³ Kuhn block with s = x in [0, 1] under the "peak" preset (opacity only on
// (0.55, 0.65) of the range): one slab of cells in six is visible, the rest is culled.
// Culled cells contribute nothing, so the image must not change; the remaining cells
// keep their relative order in the key sorters, and bitonic draws from its own buffer.
TEST_P(HaptFrameGLTest, CullingLeavesTheImageUnchanged) {
  const TetMesh mesh = cubeBlock(6, {1e6, -2e6, 5e5});
  Scene scene = makeScene(mesh, false, 1.0, {1, 1, 1});
  scene.tf = loadTransferFunction("peak");
  scene.tf.rescale(0.0, 1.0);
  for (const std::string sorter : {"radix", "bitonic"}) {
    FrameStats on, off;
    const ImageRGBA culled =
        HaptRenderer({.backend = GetParam(), .sorter = sorter, .cull = true}).render(scene, on);
    const ImageRGBA full =
        HaptRenderer({.backend = GetParam(), .sorter = sorter, .cull = false}).render(scene, off);
    double sum = 0;
    for (float v : full.pixels) sum += double(v);
    const double d = maxAbsDiff(culled, full);
    std::printf("cull on vs off (%s, %s): %.0f of %zu cells culled, max abs %.2e\n",
                GetParam().c_str(), sorter.c_str(), counter(on, counter::kCellsCulled), mesh.cellCount(), d);
    EXPECT_GT(sum, 1.0) << sorter;  // the image is not empty
    EXPECT_LE(d, 1e-6) << sorter;
    EXPECT_GT(counter(on, counter::kCellsCulled), double(mesh.cellCount()) / 2) << sorter;
    EXPECT_EQ(counter(on, counter::kCellsCulled) + counter(on, counter::kCellsDrawn), double(mesh.cellCount()));
    EXPECT_EQ(counter(off, counter::kCellsCulled), 0.0) << sorter;
    EXPECT_EQ(counter(off, counter::kCellsDrawn), double(mesh.cellCount())) << sorter;
    EXPECT_TRUE(hasNote(on, "shader variant: hapt [")) << sorter;
    if (sorter == "radix") {
      EXPECT_EQ(counter(on, counter::kOrderBytesUploaded), counter(on, counter::kCellsDrawn) * 4);
    }
  }
}

// MPVONC orders cells through the faces they share, so culling the transparent cells
// between two visible regions would cut the arcs that order them (Sorter.h,
// ordersThroughNeighbors). An 8³ Kuhn block holds a blue block A at the back and, in
// front of it across a transparent gap, a red plate B joined to a leg that reaches behind
// A. Seen from this side, B's cells are chained from the leg without passing through the
// gap: sorting only the visible cells drew parts of the plate before A (max |diff| 0.18
// against culling off). The renderer sorts every cell for such a sorter and filters the
// order, so culling on and off must agree exactly.
TEST_P(HaptFrameGLTest, MpvoncOrderIsUnchangedByCulling) {
  TetMesh mesh = ptvr::testing::kuhnGrid(8, 8, 8, 1.0 / 8.0);
  PointArray a{"s", {}};
  auto in = [](double v, double lo, double hi) { return v >= lo - 1e-9 && v <= hi + 1e-9; };
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
    const glm::dvec3 p = mesh.worldPosition(std::uint32_t(v));
    float s = 0.f;
    const bool slice = in(p.y, 0.25, 0.75);
    if (slice && in(p.x, 0.375, 0.625) && in(p.z, 0.125, 0.375)) s = 0.9f;  // A
    if (slice && in(p.z, 0.75, 1.0)) s = 0.6f;                              // B: plate
    if (slice && in(p.x, 0.0, 0.125)) s = 0.6f;                             // B: leg
    a.values.push_back(s);
  }
  mesh.arrays = {a};
  Scene scene = test::turnedScene(mesh, 96, 55, -15);
  // Zero opacity below 0.5 (cells whose four values are 0 are culled), red at 0.6, blue at 0.9.
  scene.tf = TransferFunction({{0.0, {1, 0, 0}, 0.0}, {0.5, {1, 0, 0}, 0.0}, {0.5, {1, 0, 0}, 6.0},
                               {0.6, {1, 0, 0}, 6.0}, {0.9, {0, 0, 1}, 6.0}, {1.0, {0, 0, 1}, 6.0}},
                              1.0);
  FrameStats on, off;
  const ImageRGBA culled =
      HaptRenderer({.backend = GetParam(), .sorter = "mpvonc", .cull = true}).render(scene, on);
  const ImageRGBA full =
      HaptRenderer({.backend = GetParam(), .sorter = "mpvonc", .cull = false}).render(scene, off);
  const double d = maxAbsDiff(culled, full);
  std::printf("mpvonc cull on vs off (%s): %.0f of %zu cells culled, max abs %.2e\n",
              GetParam().c_str(), counter(on, counter::kCellsCulled), mesh.cellCount(), d);
  EXPECT_GT(counter(on, counter::kCellsCulled), double(mesh.cellCount()) / 3);
  EXPECT_EQ(counter(on, counter::kCellsSorted), double(mesh.cellCount()));
  EXPECT_TRUE(hasNote(on, "the culled ones were dropped from the order"));
  EXPECT_EQ(d, 0.0);
}

// The profiling variant that fetches the mesh through texture buffers draws the same
// image as the shader storage buffers, in both interpolation modes and after a new step.
TEST_P(HaptFrameGLTest, TextureBufferFetchMatchesStorageBuffers) {
  TetMesh mesh = cubeBlock(5, {3e6, 0, -1e6});
  Scene scene = makeScene(mesh, false, 1.0, {1, 1, 1});
  for (auto interp : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
    HaptRenderer ssbo({.backend = GetParam(), .interpolation = interp});
    HaptRenderer texels({.backend = GetParam(), .interpolation = interp, .textureBuffers = true});
    for (int step = 0; step < 2; ++step) {
      if (step == 1) {  // a new time step: the scalar texture must follow the scalar buffer
        for (auto& v : mesh.arrays[0].values) v = 1.0f - v;
        ++mesh.arrays[0].revision;
      }
      FrameStats a, b;
      const ImageRGBA want = ssbo.render(scene, a);
      const ImageRGBA got = texels.render(scene, b);
      double sum = 0;
      for (float v : want.pixels) sum += double(v);
      EXPECT_GT(sum, 1.0);
      EXPECT_EQ(maxAbsDiff(want, got), 0.0) << valueName(interp)
                                            << " step " << step;
      EXPECT_TRUE(hasNote(b, "texture-buffers"));
    }
  }
}

// The same view twice draws the uploaded order again; a new view, or an opacity curve
// that changes the visible cells, sorts again; a colour-only change does not.
TEST_P(HaptFrameGLTest, SortIsSkippedWhileTheViewStays) {
  const TetMesh mesh = cubeBlock(4, {0, 0, 0});
  Scene scene = makeScene(mesh, false, 1.0, {1, 1, 1});
  scene.tf = loadTransferFunction("peak");
  scene.tf.rescale(0.0, 1.0);
  for (const std::string sorter : {"radix", "bitonic"}) {
    HaptRenderer renderer({.backend = GetParam(), .sorter = sorter});
    FrameStats first, second, moved, recoloured, widened;
    const ImageRGBA a = renderer.render(scene, first);
    const ImageRGBA b = renderer.render(scene, second);
    EXPECT_EQ(counter(first, counter::kSortSkipped), 0.0) << sorter;
    EXPECT_EQ(counter(second, counter::kSortSkipped), 1.0) << sorter;
    EXPECT_EQ(counter(second, counter::kOrderBytesUploaded), 0.0) << sorter;
    EXPECT_EQ(maxAbsDiff(a, b), 0.0) << sorter;

    Scene turned = scene;
    turned.camera.azimuth(25);
    renderer.render(turned, moved);
    EXPECT_EQ(counter(moved, counter::kSortSkipped), 0.0) << sorter;

    Scene colour = turned;  // same opacity curve, other colours: the visible set stays
    std::vector<TransferFunction::Node> nodes = colour.tf.nodes();
    for (auto& n : nodes) n.rgb = glm::dvec3(0.5);
    colour.tf = TransferFunction(nodes, 2.0);
    renderer.render(colour, recoloured);
    EXPECT_EQ(counter(recoloured, counter::kSortSkipped), 1.0) << sorter;

    Scene wide = turned;  // opaque everywhere: every cell visible again
    wide.tf = TransferFunction({{0.0, {1, 1, 1}, 1.0}, {1.0, {1, 1, 1}, 1.0}});
    renderer.render(wide, widened);
    EXPECT_EQ(counter(widened, counter::kSortSkipped), 0.0) << sorter;
    EXPECT_EQ(counter(widened, counter::kCellsCulled), 0.0) << sorter;
  }
}

// Every cell transparent: nothing is sorted or drawn, and the image is empty.
TEST_P(HaptFrameGLTest, FullyTransparentSceneDrawsNothing) {
  const TetMesh mesh = cubeBlock(2, {0, 0, 0});
  Scene scene = makeScene(mesh, true, 0.0, {1, 1, 1});
  HaptRenderer renderer({.backend = GetParam()});
  FrameStats stats;
  const ImageRGBA img = renderer.render(scene, stats);
  EXPECT_EQ(counter(stats, counter::kCellsDrawn), 0.0);
  EXPECT_EQ(counter(stats, counter::kSortSkipped), 1.0);
  for (float v : img.pixels) ASSERT_EQ(v, 0.f);
}

// No context needed: the option is read before the renderer is made.
TEST(HaptRendererOptions, BadCullValueListsValidOnes) {
  RendererOptions options;
  options.params["cull"] = "maybe";
  try {
    (void)makeHaptRenderer(options);
    FAIL() << "expected an Error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("--cull: unknown value 'maybe'; valid: on, off"),
              std::string::npos) << e.what();
  }
}

// Not per backend: the two headless backends give the same image (both are llvmpipe
// here; elsewhere EGL may be a GPU, hence a tolerance rather than equality).
TEST(HaptRendererBackendsGLTest, EglAndOsmesaAgree) {
  if (headlessBackends().size() < 2) GTEST_SKIP() << "built without OSMesa";
  TetMesh mesh = cubeBlock(3, {0, 0, 0});
  Scene scene = makeScene(mesh, false, 2.0, {1, 0.5, 0});
  scene.tf = TransferFunction({{0.0, {0, 0, 1}, 0.0}, {0.4, {1, 1, 0}, 5.0}, {1.0, {1, 0, 0}, 1.0}});
  FrameStats stats;
  const ImageRGBA a = HaptRenderer({.backend = "egl"}).render(scene, stats);
  const ImageRGBA b = HaptRenderer({.backend = "osmesa"}).render(scene, stats);
  double maxAbs = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    maxAbs = std::max(maxAbs, std::abs(double(a.pixels[i]) - double(b.pixels[i])));
  EXPECT_LT(maxAbs, 1e-5);
}

// No context needed: which sorters the renderer gets keep their order on the GPU.
TEST(HaptRendererSorters, OnlyBitonicIsGpuResident) {
  for (const auto& name : sorterNames())
    EXPECT_EQ(createGpuResidentSorter(name)->onGpu(), name == "bitonic") << name;
  EXPECT_FALSE(createSorter("bitonic")->onGpu());  // the default still reads back
  try {
    (void)createGpuResidentSorter("nope");
    FAIL() << "expected an Error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("valid: bitonic"), std::string::npos) << e.what();
  }
}
INSTANTIATE_TEST_SUITE_P(Backends, HaptFrameGLTest, ::testing::ValuesIn(headlessBackends()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace ptvr
