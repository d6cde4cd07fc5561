// Iso-surfaces in the HAPT renderer against the exact CPU reference, and both against
// geometry. Each scene is rendered by HaptRenderer (exact segments, and HAPT's
// interpolated segments where they are exact: orthographic views) and by
// ReferenceRenderer; the reference is itself checked against closed forms in
// tests/reference/ReferenceIsoTest.cpp.
//
//   (a) the distance field of a sphere on a Kuhn grid: the iso-surface's silhouette radius,
//       measured from the alpha coverage, is the sphere's (within the interpolation error)
//   (b) iso-values at vertex values: each ray hits the surface once
//   (c) iso-values outside the data range: nothing drawn, the image without them
//   (d) many iso-values inside one cell, composited in ray order
//   (e) a real mesh (post.vtk) with two iso-surfaces inside a translucent volume
//
// A failure writes the HAPT image, the reference image and their difference (gain 10)
// under PTVR_TEST_OUTPUT/iso/.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "core/IsoSurface.h"
#include "gl/Context.h"
#include "hapt/HaptParams.h"
#include "hapt/HaptRenderer.h"
#include "image/ImageCompare.h"
#include "image/ImageIO.h"
#include "io/MeshReader.h"
#include "../common/StatsChecks.h"
#include "../common/TestScene.h"
#include "reference/ReferenceRenderer.h"
#include "scene/IsoOptionText.h"
#include "sort/testing/SyntheticMeshes.h"
#include "render/Counters.h"

namespace ptvr {
namespace {

const char* modeName(HaptInterpolation m) { return valueName(m).data(); }  // a literal: terminated

// The unit cube [0, 1]³ (or [lo, hi]³) in n³ Kuhn cells with the scalar f(world position).
template <class F>
TetMesh grid(int n, double lo, double hi, F f) {
  TetMesh m = ptvr::testing::kuhnGrid(n, n, n, (hi - lo) / n, glm::dvec3(lo));
  for (std::size_t v = 0; v < m.vertexCount(); ++v)
    m.arrays[0].values[v] = float(f(m.worldPosition(std::uint32_t(v))));
  m.arrays[0].name = "s";
  return m;
}

// Looking at the focal point from `distance` away, turned by azimuth and elevation.
Camera viewOf(const TetMesh& mesh, glm::dvec3 focal, double distance, bool parallel,
              double parallelScale, double azimuth = 30, double elevation = 20) {
  Camera c;
  c.focalPoint = focal;
  c.position = focal + glm::dvec3(0, 0, distance);
  c.viewUp = {0, 1, 0};
  c.azimuth(azimuth);
  c.elevation(elevation);
  c.orthogonalizeViewUp();
  c.parallel = parallel;
  c.parallelScale = parallelScale;
  c.resetClippingRange(mesh.bounds());
  return c;
}

Scene sceneOf(const TetMesh& mesh, const Camera& camera, int size) {
  Scene s;
  s.mesh = &mesh;
  s.camera = camera;
  s.width = s.height = size;
  const auto [lo, hi] = std::minmax_element(mesh.arrays[0].values.begin(), mesh.arrays[0].values.end());
  s.tf = TransferFunction({{*lo, {0.3, 0.5, 1.0}, 0.3}, {*hi, {1.0, 0.6, 0.2}, 0.6}}, 1.0);
  return s;
}

ImageRGBA renderReference(const Scene& s) {
  RendererOptions options;
  options.threads = 2;
  FrameStats stats;
  return ReferenceRenderer(options).render(s, stats);
}

// One HAPT renderer per interpolation mode for the whole test: each makes its own context
// and compiles its shader variants once.
class HaptPair {
public:
  explicit HaptPair(const std::string& backend)
      : exact_({.backend = backend, .interpolation = HaptInterpolation::Exact}),
        hapt_({.backend = backend, .interpolation = HaptInterpolation::Hapt}) {}
  ImageRGBA render(HaptInterpolation mode, const Scene& s) {
    FrameStats stats;
    return (mode == HaptInterpolation::Exact ? exact_ : hapt_).render(s, stats);
  }

private:
  HaptRenderer exact_, hapt_;
};

std::string testName() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  std::replace(name.begin(), name.end(), '/', '_');
  return name;
}

int failureCount() {
  return ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count();
}

// After a check that failed since `before` (a failureCount()): the images and their
// difference, for a person to look at.
void writeOnFailure(int before, const std::string& label, const ImageRGBA& got, const ImageRGBA& want) {
  if (failureCount() == before) return;
  const std::filesystem::path dir = std::filesystem::path(PTVR_TEST_OUTPUT) / "iso";
  std::filesystem::create_directories(dir);
  const std::string base = (dir / (testName() + "_" + label)).string();
  writeImage(got, base + "_hapt.png");
  writeImage(want, base + "_reference.png");
  writeImage(diffImage(got, want, 10.0), base + "_diff.png");
  std::printf("wrote %s_{hapt,reference,diff}.png\n", base.c_str());
}

int nonFinite(const ImageRGBA& img) {
  return int(std::count_if(img.pixels.begin(), img.pixels.end(), [](float v) { return !std::isfinite(v); }));
}

class IsoSurfaceGLTest : public ::testing::TestWithParam<std::string> {};

// (a) s = |p| on [−1, 1]³ in 16³ Kuhn cells (h = 0.125), an opaque surface at r = 0.6,
// surfaces only. The radius in pixels is sqrt(covered pixels / π); the sphere's own is
// r / parallelScale · H/2 (orthographic) or H/2 · tan(asin(r/D)) / tan(θ/2)
// (perspective, eye at distance D). The piecewise-linear interpolant of a convex field
// lies above it, so the surface is a little inside the sphere: by at most
// (h√3)²/(8r) ≈ 0.01 (≈ 0.5 px here). Tolerance: −1 px … +0.5 px against the sphere
// (the interpolation error plus the coverage count's rounding), and 0.25 px between the
// two renderers, which see the same interpolant. Measured: sphere 28.80 px, reference and
// HAPT 28.62 px (orthographic); 27.18 and 27.02 px (perspective).
TEST_P(IsoSurfaceGLTest, SphereSilhouetteHasTheSphereRadius) {
  HaptPair gpu(GetParam());
  const double r = 0.6;
  const TetMesh mesh = grid(16, -1, 1, [](const glm::dvec3& p) { return glm::length(p); });
  const int size = 96;
  for (bool parallel : {true, false}) {
    const double distance = 4.0;
    Scene s = sceneOf(mesh, viewOf(mesh, glm::dvec3(0.0), distance, parallel, 1.0), size);
    s.volume = false;
    s.isoSurfaces = {{r, {1.0, 0.8, 0.3}, 1.0}};
    const double expected =
        parallel ? r / s.camera.parallelScale * size / 2
                 : size / 2.0 * std::tan(std::asin(r / distance)) /
                       std::tan(s.camera.viewAngle / 2 * std::numbers::pi / 180);
    auto radius = [&](const ImageRGBA& img) {
      int covered = 0;
      for (int j = 0; j < img.height; ++j)
        for (int i = 0; i < img.width; ++i) covered += img.at(i, j)[3] > 0.5f;
      return std::sqrt(covered / std::numbers::pi);
    };
    const ImageRGBA ref = renderReference(s);
    const double refRadius = radius(ref);
    std::printf("sphere r=%.2f (%s): expected %.3f px, reference %.3f px\n", r,
                parallel ? "ortho" : "perspective", expected, refRadius);
    EXPECT_GE(refRadius, expected - 1.0);
    EXPECT_LE(refRadius, expected + 0.5);
    for (HaptInterpolation mode : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
      if (mode == HaptInterpolation::Hapt && !parallel) continue;  // exact only when orthographic
      const int before = failureCount();
      const ImageRGBA img = gpu.render(mode, s);
      const double got = radius(img);
      std::printf("sphere r=%.2f (%s, %s, %s): hapt %.3f px\n", r, GetParam().c_str(),
                  modeName(mode), parallel ? "ortho" : "perspective", got);
      EXPECT_EQ(nonFinite(img), 0);
      EXPECT_GE(got, expected - 1.0) << modeName(mode);
      EXPECT_LE(got, expected + 0.5) << modeName(mode);
      EXPECT_NEAR(got, refRadius, 0.25) << modeName(mode);
      writeOnFailure(before, std::string(modeName(mode)) + (parallel ? "_ortho" : "_persp"), img, ref);
    }
  }
}

// Pixels where HAPT's alpha differs from the reference's by more than 0.01, leaving out
// the edges of the reference's coverage (pixels next to one of another alpha), where
// rasterisation and the reference's pixel-centre ray may disagree on the silhouette.
int alphaMismatches(const ImageRGBA& got, const ImageRGBA& want, int* interior = nullptr) {
  int wrong = 0, inner = 0;
  for (int j = 1; j + 1 < want.height; ++j)
    for (int i = 1; i + 1 < want.width; ++i) {
      const float a = want.at(i, j)[3];
      bool edge = false;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) edge = edge || std::abs(want.at(i + di, j + dj)[3] - a) > 1e-3f;
      if (edge) continue;
      if (a > 0) ++inner;
      if (std::abs(got.at(i, j)[3] - a) > 0.01f) ++wrong;
    }
  if (interior) *interior = inner;
  return wrong;
}

// (b) A surface of opacity ½ at a value many vertices have: hit once, α = ½ (twice would
// be ¾, never would be 0). Fields on [0, 1]³ in 4³ cells, vertex values multiples of
// 1/16 (exact in float); no interior pixel's α may be off (alphaMismatches).
void expectHitOnce(HaptPair& gpu, const std::string& backend, const TetMesh& mesh,
                   const std::string& field) {
  for (bool parallel : {true, false}) {
    Scene s = sceneOf(mesh, viewOf(mesh, glm::dvec3(0.5), 3.0, parallel, 0.9), 64);
    s.volume = false;
    s.isoSurfaces = {{0.5, {1, 1, 1}, 0.5}};
    const ImageRGBA ref = renderReference(s);
    for (HaptInterpolation mode : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
      if (mode == HaptInterpolation::Hapt && !parallel) continue;
      const int before = failureCount();
      const ImageRGBA img = gpu.render(mode, s);
      int interior = 0;
      const int wrong = alphaMismatches(img, ref, &interior);
      std::printf("iso at vertex values (%s, %s, %s, %s): %d of %d interior pixels off\n",
                  field.c_str(), backend.c_str(), modeName(mode), parallel ? "ortho" : "perspective",
                  wrong, interior);
      EXPECT_EQ(nonFinite(img), 0);
      EXPECT_GT(interior, 400);
      EXPECT_EQ(wrong, 0) << field << " " << modeName(mode) << (parallel ? " ortho" : " perspective");
      writeOnFailure(before, std::string(modeName(mode)) + (parallel ? "_ortho" : "_persp"), img, ref);
    }
  }
}

// s = x + y/2 + z/4: the surface passes through vertices (and across cells) but contains
// no edge of the grid.
TEST_P(IsoSurfaceGLTest, IsoValueAtAVertexValueIsHitOnce) {
  HaptPair gpu(GetParam());
  const TetMesh mesh = grid(4, 0, 1, [](const glm::dvec3& p) { return p.x + 0.5 * p.y + 0.25 * p.z; });
  expectHitOnce(gpu, GetParam(), mesh, "s=x+y/2+z/4");
}

// s = x: the surface is made of cell faces whose three vertices all have the value, so
// the two cells on either side must agree exactly on the scalar there (the reference
// carries it from one cell to the next; the GL renderer computes it in each cell).
// Measured with the first HAPT iso shader: hapt mode passes, exact mode gets α wrong
// on 103 of 484 (orthographic) and 125 of 642 (perspective) interior pixels, because each
// cell evaluates its own plane equation at the shared face and gets v ± 1 ulp.
TEST_P(IsoSurfaceGLTest, IsoSurfaceOnCellFacesIsHitOnce) {
  HaptPair gpu(GetParam());
  const TetMesh mesh = grid(4, 0, 1, [](const glm::dvec3& p) { return p.x; });
  expectHitOnce(gpu, GetParam(), mesh, "s=x");
}

// (c) Values below, above and at the maximum of the data (the half-open rule never reaches
// the maximum from inside) draw nothing: the image equals the one without surfaces, and
// with the volume off it is empty. Both come out of the same shader arithmetic on the
// volume, so the bound is float rounding (measured: 0).
TEST_P(IsoSurfaceGLTest, IsoOutsideTheRangeDrawsNothing) {
  HaptPair gpu(GetParam());
  const TetMesh mesh = grid(4, 0, 1, [](const glm::dvec3& p) { return 0.2 + 0.5 * p.x * p.y + 0.3 * p.z; });
  Scene s = sceneOf(mesh, viewOf(mesh, glm::dvec3(0.5), 3.0, false, 1.0), 64);
  const float hi = *std::max_element(mesh.arrays[0].values.begin(), mesh.arrays[0].values.end());
  for (HaptInterpolation mode : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
    s.volume = true;
    s.isoSurfaces.clear();
    int before = failureCount();
    const ImageRGBA plain = gpu.render(mode, s);
    s.isoSurfaces = {{-5.0, {1, 1, 1}, 1.0}, {7.0, {1, 0, 1}, 0.5}, {double(hi), {0, 1, 1}, 1.0}};
    const ImageRGBA withIso = gpu.render(mode, s);
    const ImageDiff d = compareImages(withIso, plain);
    std::printf("iso outside the range (%s, %s): max abs %.2e vs no iso\n", GetParam().c_str(),
                modeName(mode), d.maxAbs);
    double sum = 0;
    for (float v : plain.pixels) sum += v;
    EXPECT_GT(sum, 1.0);
    EXPECT_LE(d.maxAbs, 1e-6) << modeName(mode);
    writeOnFailure(before, std::string(modeName(mode)) + "_volume", withIso, plain);
    s.volume = false;
    before = failureCount();
    const ImageRGBA none = gpu.render(mode, s);
    const ImageRGBA empty(s.width, s.height);
    EXPECT_EQ(compareImages(none, empty).maxAbs, 0.0) << modeName(mode);
    writeOnFailure(before, std::string(modeName(mode)) + "_surfaces_only", none, empty);
  }
}

// RMSE and max |error| of HAPT against the reference, with the silhouette of the mesh left
// out of the max (its pixels are covered or not by rasterisation rules, not by the
// integral: see alphaMismatches).
struct Agreement {
  double rmse = 0, maxAbs = 0, maxInterior = 0;
  double fractionOver002 = 0;  // of all pixels, some channel off by more than 0.02
  int worstX = -1, worstY = -1;
};

std::string pixelText(const ImageRGBA& img, int x, int y) {
  if (x < 0) return "-";
  const float* p = img.at(x, y);
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f %.3f %.3f %.3f)", p[0], p[1], p[2], p[3]);
  return buf;
}

Agreement agreement(const ImageRGBA& got, const ImageRGBA& want) {
  Agreement a;
  const ImageDiff d = compareImages(got, want);
  a.rmse = d.rmse;
  a.maxAbs = d.maxAbs;
  a.worstX = d.worstX;
  a.worstY = d.worstY;
  int over = 0;
  for (std::size_t p = 0; p < want.pixels.size(); p += 4) {
    bool off = false;
    for (int k = 0; k < 4; ++k) off = off || std::abs(got.pixels[p + k] - want.pixels[p + k]) > 0.02f;
    over += off;
  }
  a.fractionOver002 = double(over) / double(want.pixels.size() / 4);
  for (int j = 1; j + 1 < want.height; ++j)
    for (int i = 1; i + 1 < want.width; ++i) {
      bool silhouette = false;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) silhouette = silhouette || want.at(i + di, j + dj)[3] == 0.0f;
      if (silhouette) continue;
      for (int k = 0; k < 4; ++k)
        a.maxInterior = std::max(a.maxInterior, double(std::abs(got.at(i, j)[k] - want.at(i, j)[k])));
    }
  return a;
}

// (d) Twelve surfaces (beyond HAPT's original four) inside one tetrahedron with a linear
// field, translucent, in a translucent volume: every ray crosses several in one segment.
// The reference composites them in ray order exactly; HAPT should agree to float rounding
// of the hit points and the shading. Measured: RMSE 4e-8 (ortho) / 1e-6 (perspective),
// interior max 4e-7, max 9e-5 on the silhouette. Tolerances as for the volume alone in
// tests/hapt (RMSE 2e-4, interior max 3e-3): float rounding with room for other drivers.
TEST_P(IsoSurfaceGLTest, ManyIsoValuesInOneCell) {
  HaptPair gpu(GetParam());
  TetMesh mesh;
  mesh.setWorldPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.3, 1}});
  mesh.tets = {{0, 1, 2, 3}};
  mesh.arrays = {{"s", {0.f, 1.f, 2.f, 3.f}}};
  for (bool parallel : {true, false}) {
    Scene s = sceneOf(mesh, viewOf(mesh, mesh.bounds().center(), 3.0, parallel, 0.75), 64);
    for (int k = 0; k < 12; ++k)
      s.isoSurfaces.push_back({0.2 + 0.22 * k, isoPaletteColor(std::size_t(k)), 0.25});
    std::swap(s.isoSurfaces[2], s.isoSurfaces[9]);  // any order in the scene
    const ImageRGBA ref = renderReference(s);
    for (HaptInterpolation mode : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
      if (mode == HaptInterpolation::Hapt && !parallel) continue;
      const int before = failureCount();
      const ImageRGBA img = gpu.render(mode, s);
      const Agreement a = agreement(img, ref);
      std::printf("12 iso-values in one cell (%s, %s, %s): RMSE %.2e max abs %.2e interior %.2e\n",
                  GetParam().c_str(), modeName(mode), parallel ? "ortho" : "perspective", a.rmse,
                  a.maxAbs, a.maxInterior);
      EXPECT_EQ(nonFinite(img), 0);
      EXPECT_LT(a.rmse, 2e-4) << modeName(mode);
      EXPECT_LT(a.maxInterior, 3e-3) << modeName(mode);
      writeOnFailure(before, std::string(modeName(mode)) + (parallel ? "_ortho" : "_persp"), img, ref);
    }
  }
}

// (e) post.vtk (Pressure 0.355 … 1.641): two translucent surfaces at 0.6 and 1.1 inside a
// translucent volume, 128², perspective (exact segments) and orthographic (both modes).
// Measured (llvmpipe, egl and osmesa alike): RMSE 6.5e-4 perspective, 4.7e-4
// orthographic; max |error| 0.091 / 0.085 at one pixel, (69, 67), where both renderers hit
// the same surfaces (equal α) but shade them differently (n·l off by ~25%: the float
// gradient interpolation in a thin cell); 2 of 16384 pixels are off by more than 0.02.
// Tolerances, with about 2× margin: RMSE < 1.5e-3, max < 0.2 (a mis-shaded pixel can be
// off by up to opacity × diffuse = 0.45), and at most 0.1% of pixels (16) off by > 0.02.
TEST_P(IsoSurfaceGLTest, RealMeshWithTwoSurfacesMatchesReference) {
  HaptPair gpu(GetParam());
  const TetMesh mesh = readMesh(std::string(PTVR_SOURCE_DIR) + "/meshes/post.vtk");
  for (bool parallel : {false, true}) {
    Scene s = test::turnedScene(mesh, 128, 30, 35, parallel);
    s.tf = TransferFunction({{0.35, {0.2, 0.3, 1.0}, 0.02}, {1.0, {0.3, 1.0, 0.4}, 0.15},
                             {1.65, {1.0, 0.3, 0.1}, 0.4}},
                            1.0);
    s.isoSurfaces = {{0.6, {0.3, 0.7, 1.0}, 0.45}, {1.1, {1.0, 0.8, 0.2}, 0.6}};
    const ImageRGBA ref = renderReference(s);
    for (HaptInterpolation mode : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
      if (mode == HaptInterpolation::Hapt && !parallel) continue;
      const int before = failureCount();
      const ImageRGBA img = gpu.render(mode, s);
      const Agreement a = agreement(img, ref);
      std::printf("post.vtk, iso 0.6 and 1.1 (%s, %s, %s): RMSE %.2e max abs %.2e interior %.2e, "
                  "%.3f%% of pixels off by > 0.02; worst at (%d, %d): hapt %s, reference %s\n",
                  GetParam().c_str(), modeName(mode), parallel ? "ortho" : "perspective", a.rmse,
                  a.maxAbs, a.maxInterior, 100 * a.fractionOver002, a.worstX, a.worstY,
                  pixelText(img, a.worstX, a.worstY).c_str(), pixelText(ref, a.worstX, a.worstY).c_str());
      EXPECT_EQ(nonFinite(img), 0);
      EXPECT_LT(a.rmse, 1.5e-3) << modeName(mode);
      EXPECT_LT(a.maxAbs, 0.2) << modeName(mode);
      EXPECT_LE(a.fractionOver002, 1e-3) << modeName(mode);
      writeOnFailure(before, std::string(modeName(mode)) + (parallel ? "_ortho" : "_persp"), img, ref);
    }
  }
}

// (f) Unlit surfaces (--light none, or any light without diffuse and specular terms) take
// the HAPT_ISO_UNLIT variant: no gradients are computed or uploaded, and the image is the
// one the full shading gives with a specular term of 1e-30 (which keeps the normals), and
// the reference's.
TEST_P(IsoSurfaceGLTest, UnlitSurfacesNeedNoGradients) {
  const TetMesh mesh = readMesh(std::string(PTVR_SOURCE_DIR) + "/meshes/post.vtk");
  Scene s = test::turnedScene(mesh, 96, 30, 35);
  s.tf = TransferFunction({{0.35, {0.2, 0.3, 1.0}, 0.02}, {1.65, {1.0, 0.3, 0.1}, 0.2}}, 1.0);
  s.isoSurfaces = {{0.6, {0.3, 0.7, 1.0}, 0.45}, {1.1, {1.0, 0.8, 0.2}, 0.6}};
  s.light = parseLight("--light", "none");
  Scene lit = s;
  lit.light.specular = 1e-30;
  ASSERT_TRUE(lit.light.needsNormals());
  const ImageRGBA ref = renderReference(s);
  for (HaptInterpolation mode : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
    HaptRenderer renderer({.backend = GetParam(), .interpolation = mode});
    FrameStats unlitStats, litStats;
    const ImageRGBA unlit = renderer.render(s, unlitStats);
    const ImageRGBA full = renderer.render(lit, litStats);
    double maxDiff = 0, sum = 0;
    for (std::size_t i = 0; i < unlit.pixels.size(); ++i) {
      maxDiff = std::max(maxDiff, std::abs(double(unlit.pixels[i]) - double(full.pixels[i])));
      sum += unlit.pixels[i];
    }
    const Agreement a = agreement(unlit, ref);
    std::printf("unlit (%s, %s): max |unlit - lit with specular 1e-30| %.2e; against the "
                "reference RMSE %.2e max abs %.2e\n",
                GetParam().c_str(), modeName(mode), maxDiff, a.rmse, a.maxAbs);
    EXPECT_GT(sum, 1.0);
    EXPECT_LE(maxDiff, 1e-6) << modeName(mode);
    EXPECT_EQ(test::counter(unlitStats, counter::kGradientBytesUploaded), 0.0);
    EXPECT_GT(test::counter(litStats, counter::kGradientBytesUploaded), 0.0);
    EXPECT_TRUE(test::hasNote(unlitStats, " iso 2 unlit"));
    if (mode == HaptInterpolation::Exact) {
      EXPECT_LT(a.rmse, 1.5e-3);
      EXPECT_LT(a.maxAbs, 0.2);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, IsoSurfaceGLTest, ::testing::ValuesIn(headlessBackends()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace ptvr
