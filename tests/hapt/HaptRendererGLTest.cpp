// The HAPT renderer against analytic images: with constant colour C and attenuation τ
// the exact pixel is C·(1 − exp(−τ·L)), L the length of the pixel's ray inside the
// mesh, whatever the order of the cells. One tetrahedron and a Kuhn-split cube block,
// orthographic and perspective, on every headless backend.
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
#include "sort/testing/SyntheticMeshes.h"
#include "reference/ReferenceRenderer.h"
#include "sort/SorterRegistry.h"
#include "sort/gl/GlSorters.h"
#include "render/Counters.h"

namespace ptvr {
namespace {

const bool kGlSorters = (registerGlSorters(), true);  // "bitonic", as the front ends have it

using test::counter;
using test::hasNote;

struct Plane {
  glm::dvec3 n;
  double d;  // inside: n·x + d ≥ 0
};

// The convex region's chord along the ray (world units).
double chord(const std::vector<Plane>& planes, const Ray& ray) {
  double t0 = ray.tNear, t1 = ray.tFar;
  for (const auto& p : planes) {
    const double num = glm::dot(p.n, ray.origin) + p.d, den = glm::dot(p.n, ray.direction);
    if (den == 0) {
      if (num < 0) return 0;
      continue;
    }
    const double t = -num / den;
    if (den > 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  return std::max(0.0, t1 - t0);
}

TetMesh singleTet() {
  TetMesh m;
  m.setWorldPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.3, 1}});
  m.tets = {{0, 1, 2, 3}};
  m.arrays = {{"s", {0.f, 1.f, 2.f, 3.f}}};
  return m;
}

// n³ unit cubes, each split into 6 tetrahedra around its main diagonal (Kuhn), offset far
// from the world origin to exercise the camera-relative transform.
TetMesh cubeBlock(int n, glm::dvec3 offset) {
  // The unit cube at `offset` in n³ Kuhn cells, the same builder the sorter tests use.
  TetMesh m = ptvr::testing::kuhnGrid(n, n, n, 1.0 / double(n), offset);
  std::vector<glm::dvec3> world;
  for (std::size_t v = 0; v < m.vertexCount(); ++v) world.push_back(m.worldPosition(std::uint32_t(v)));
  PointArray a{"x", {}};
  for (const auto& w : world) a.values.push_back(float(w.x - offset.x));
  m.arrays = {a};
  return m;
}

std::vector<Plane> tetPlanes(const TetMesh& m) {
  std::vector<Plane> planes;
  const auto& t = m.tets[0];
  for (int f = 0; f < 4; ++f) {
    const glm::dvec3 a = m.worldPosition(t[(f + 1) % 4]), b = m.worldPosition(t[(f + 2) % 4]),
                     c = m.worldPosition(t[(f + 3) % 4]), v = m.worldPosition(t[f]);
    glm::dvec3 n = glm::cross(b - a, c - a);
    if (glm::dot(n, v - a) < 0) n = -n;
    planes.push_back({n, -glm::dot(n, a)});
  }
  return planes;
}

std::vector<Plane> boxPlanes(const Bounds& b) {
  return {{{1, 0, 0}, -b.lo.x}, {{-1, 0, 0}, b.hi.x}, {{0, 1, 0}, -b.lo.y},
          {{0, -1, 0}, b.hi.y}, {{0, 0, 1}, -b.lo.z}, {{0, 0, -1}, b.hi.z}};
}

struct Errors {
  double maxAbs = 0, mean = 0;
  int nan = 0;
};

Errors compare(const ImageRGBA& img, const Scene& scene, const std::vector<Plane>& planes,
               double tau, glm::dvec3 colour) {
  Errors e;
  for (int j = 0; j < img.height; ++j)
    for (int i = 0; i < img.width; ++i) {
      const double alpha = 1 - std::exp(-tau * chord(planes, scene.camera.pixelRay(i, j, img.width, img.height)));
      const float* p = img.at(i, j);
      for (int c = 0; c < 4; ++c) {
        if (!std::isfinite(p[c])) ++e.nan;
        const double want = c < 3 ? colour[c] * alpha : alpha;
        const double d = std::abs(double(p[c]) - want);
        e.maxAbs = std::max(e.maxAbs, d);
        e.mean += d;
      }
    }
  e.mean /= double(img.width) * img.height * 4;
  return e;
}

Scene makeScene(const TetMesh& mesh, bool parallel, double tau, glm::dvec3 colour) {
  Scene s = test::turnedScene(mesh, 96, 30, 20, parallel);
  s.tf = TransferFunction({{-10, colour, tau}, {10, colour, tau}}, 1.0);
  return s;
}

class HaptRendererGLTest : public ::testing::TestWithParam<std::string> {};

const char* modeName(HaptInterpolation m) { return valueName(m).data(); }  // a literal: terminated

// Thresholds: max |error| is set by silhouette pixels (coverage is decided at the pixel
// centre, where the chord is near 0, so a pixel there is either right or nearly right);
// the mean is float rounding. HAPT's screen-linear interpolation of the thickness is an
// approximation under perspective, hence its looser bound.
void expectClose(const Errors& e, HaptInterpolation mode, bool parallel) {
  const bool loose = mode == HaptInterpolation::Hapt && !parallel;
  EXPECT_EQ(e.nan, 0);
  EXPECT_LT(e.maxAbs, loose ? 0.1 : 3e-3);
  EXPECT_LT(e.mean, loose ? 5e-3 : 2e-4);
}

TEST_P(HaptRendererGLTest, SingleTetMatchesChordImage) {
  const TetMesh mesh = singleTet();
  for (HaptInterpolation mode : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
    HaptRenderer renderer({.backend = GetParam(), .interpolation = mode});
    for (bool parallel : {true, false}) {
      const Scene scene = makeScene(mesh, parallel, 2.0, {1.0, 0.5, 0.25});
      FrameStats stats;
      const ImageRGBA img = renderer.render(scene, stats);
      const Errors e = compare(img, scene, tetPlanes(mesh), 2.0, {1.0, 0.5, 0.25});
      std::printf("single tet (%s, %s, %s): max abs %.2e mean %.2e\n", GetParam().c_str(),
                  modeName(mode), parallel ? "ortho" : "perspective", e.maxAbs, e.mean);
      expectClose(e, mode, parallel);
    }
  }
}

TEST_P(HaptRendererGLTest, CubeBlockMatchesChordImage) {
  const TetMesh mesh = cubeBlock(3, {1e6, -2e6, 5e5});
  for (HaptInterpolation mode : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
    HaptRenderer renderer({.backend = GetParam(), .interpolation = mode});
    for (bool parallel : {true, false}) {
      const Scene scene = makeScene(mesh, parallel, 1.5, {0.2, 0.6, 1.0});
      FrameStats stats;
      const ImageRGBA img = renderer.render(scene, stats);
      const Errors e = compare(img, scene, boxPlanes(mesh.bounds()), 1.5, {0.2, 0.6, 1.0});
      std::printf("cube block, %zu tets (%s, %s, %s): max abs %.2e mean %.2e\n",
                  mesh.cellCount(), GetParam().c_str(), modeName(mode),
                  parallel ? "ortho" : "perspective", e.maxAbs, e.mean);
      expectClose(e, mode, parallel);
    }
  }
}

TEST_P(HaptRendererGLTest, CameraInsideTheMesh) {
  // Cells crossing the near plane and cells around the eye are clipped, not dropped, in
  // both modes (hapt mode sends them down the exact path); the image is the chord from
  // the near plane to the far side of the box.
  const TetMesh mesh = cubeBlock(4, {0, 0, 0});
  Scene scene = makeScene(mesh, false, 1.5, {1.0, 1.0, 1.0});
  test::eyeInsideTheUnitCube(scene.camera);
  for (HaptInterpolation mode : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
    HaptRenderer renderer({.backend = GetParam(), .interpolation = mode});
    FrameStats stats;
    const ImageRGBA img = renderer.render(scene, stats);
    const Errors e = compare(img, scene, boxPlanes(mesh.bounds()), 1.5, {1.0, 1.0, 1.0});
    std::printf("camera inside, %zu tets (%s, %s): max abs %.2e mean %.2e\n", mesh.cellCount(),
                GetParam().c_str(), modeName(mode), e.maxAbs, e.mean);
    if (mode == HaptInterpolation::Exact) {
      expectClose(e, mode, false);
    } else {
      // HAPT's screen-linear thickness is far off for the cells next to the eye, which
      // span much of the 60° view (measured: max 0.32, mean 0.037; the near-plane cells
      // themselves take the exact path and match to 1e-6 when every cell is sent there).
      EXPECT_EQ(e.nan, 0);
      EXPECT_LT(e.maxAbs, 0.4);
      EXPECT_LT(e.mean, 0.05);
    }
  }
}

// The near plane cuts through the block: what lies in front of it is gone, every cell it
// crosses is clipped there (in hapt mode it used to be dropped, leaving a hole).
TEST_P(HaptRendererGLTest, NearPlaneThroughTheMesh) {
  const TetMesh mesh = cubeBlock(4, {0, 0, 0});
  Scene scene = makeScene(mesh, false, 1.5, {1.0, 1.0, 1.0});
  const double toCentre = glm::length(scene.camera.focalPoint - scene.camera.position);
  scene.camera.nearClip = toCentre - 0.1;  // just in front of the centre
  scene.camera.farClip = toCentre + 2.0;
  for (HaptInterpolation mode : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
    HaptRenderer renderer({.backend = GetParam(), .interpolation = mode});
    FrameStats stats;
    const ImageRGBA img = renderer.render(scene, stats);
    const Errors e = compare(img, scene, boxPlanes(mesh.bounds()), 1.5, {1.0, 1.0, 1.0});
    std::printf("near plane through the block (%s, %s): max abs %.2e mean %.2e\n",
                GetParam().c_str(), modeName(mode), e.maxAbs, e.mean);
    expectClose(e, mode, false);
  }
}

// Transfer-function breakpoints inside cells: the segment splitting makes the GPU image
// match the exact CPU reference; the average-τ approximation does not.
TEST_P(HaptRendererGLTest, BreakpointsInsideCellsMatchReference) {
  TetMesh mesh = cubeBlock(4, {0, 0, 0});
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
    const glm::dvec3 p = mesh.worldPosition(std::uint32_t(v));
    mesh.arrays[0].values[v] = float(0.6 * p.x + 0.3 * p.y + 0.1 * p.z);
  }
  Scene scene = makeScene(mesh, false, 1.0, {1, 1, 1});
  scene.tf = TransferFunction({{0.0, {0, 0, 1}, 0.0},
                               {0.3, {0, 1, 0}, 0.5},
                               {0.37, {1, 1, 0}, 12.0},
                               {0.42, {1, 0, 0}, 0.3},
                               {0.7, {1, 0, 1}, 3.0},
                               {1.0, {1, 1, 1}, 0.5}},
                              1.0);
  FrameStats stats;
  const ImageRGBA ref = ReferenceRenderer(RendererOptions{}).render(scene, stats);
  for (bool parallel : {false, true}) {
    scene.camera.parallel = parallel;
    const ImageRGBA want = parallel ? ReferenceRenderer(RendererOptions{}).render(scene, stats) : ref;
    for (HaptIntegration integration :
         {HaptIntegration::Ppi, HaptIntegration::PsiTable, HaptIntegration::Linear,
          HaptIntegration::Preint, HaptIntegration::PreintWhole}) {
      HaptRenderer renderer({.backend = GetParam(), .integration = integration});
      const ImageRGBA got = renderer.render(scene, stats);
      double sum = 0, maxAbs = 0;
      int nan = 0;
      for (std::size_t i = 0; i < got.pixels.size(); ++i) {
        if (!std::isfinite(got.pixels[i])) ++nan;
        const double d = double(got.pixels[i]) - double(want.pixels[i]);
        sum += d * d;
        maxAbs = std::max(maxAbs, std::abs(d));
      }
      const double rmse = std::sqrt(sum / double(got.pixels.size()));
      const char* name = valueName(integration).data();
      std::printf("breakpoints vs reference (%s, %s, %s): RMSE %.2e max abs %.2e\n",
                  GetParam().c_str(), parallel ? "ortho" : "perspective", name, rmse, maxAbs);
      EXPECT_EQ(nan, 0);
      if (integration == HaptIntegration::Ppi) {
        EXPECT_LT(rmse, 2e-4);
        EXPECT_LT(maxAbs, 3e-3);
      }
      if (integration == HaptIntegration::Preint) {
        // the 128×128×64 table's interpolation error across this narrow τ = 12 peak, on
        // the adapted scalar axis read piece by piece (measured RMSE 4.2e-5, max 2.7e-4;
        // preint-whole, the uniform axis in one lookup: RMSE 3.4e-4, max 5.3e-3;
        // PreintegrationTableTest has the table alone)
        EXPECT_LT(rmse, 1e-4);
        EXPECT_LT(maxAbs, 1e-3);
      }
      if (integration == HaptIntegration::PreintWhole) {  // the uniform axis, one fetch
        EXPECT_LT(rmse, 1e-3);
        EXPECT_LT(maxAbs, 1.5e-2);
      }
      if (integration == HaptIntegration::PsiTable) {  // the table's own error (see TableError)
        EXPECT_LT(rmse, 1e-3);
        EXPECT_LT(maxAbs, 1e-2);
      }
    }
  }
}

TEST_P(HaptRendererGLTest, UnknownSorterListsValidNames) {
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
TEST_P(HaptRendererGLTest, GpuResidentBitonicMatchesStd) {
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
TEST_P(HaptRendererGLTest, SorterIsPreparedOncePerMesh) {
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
TEST_P(HaptRendererGLTest, CullingLeavesTheImageUnchanged) {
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
TEST_P(HaptRendererGLTest, MpvoncOrderIsUnchangedByCulling) {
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
TEST_P(HaptRendererGLTest, TextureBufferFetchMatchesStorageBuffers) {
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
TEST_P(HaptRendererGLTest, SortIsSkippedWhileTheViewStays) {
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
TEST_P(HaptRendererGLTest, FullyTransparentSceneDrawsNothing) {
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

INSTANTIATE_TEST_SUITE_P(Backends, HaptRendererGLTest, ::testing::ValuesIn(headlessBackends()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace ptvr
