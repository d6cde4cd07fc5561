// Iso-surfaces in the HAPT renderer. First shaders/iso_shade.glsl against isoCrossed and
// shadeIsoSurface (core/IsoSurface.h) on one table of inputs; then whole images of small
// convex meshes against a per-pixel composition computed here: the pixel's ray is
// clipped against every cell, the surfaces hit in each (half-open rule, u = (v − s0) /
// (s1 − s0), gradient from TetMesh::vertexGradients interpolated barycentrically) are
// shaded with shadeIsoSurface and composited front to back with the constant-τ volume
// between them. Orthographic (where both interpolation modes are exact) and perspective
// (exact mode), on every headless backend.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include "../gl/GLTestFixture.h"
#include "../gl/VertexKernel.h"
#include "core/VertexGradients.h"
#include "gl/Bindings.h"
#include "gl/Handles.h"
#include "gl/Program.h"
#include "hapt/HaptParams.h"
#include "hapt/HaptRenderer.h"
#include "../common/StatsChecks.h"
#include "sort/testing/SyntheticMeshes.h"
#include "render/Counters.h"

namespace ptvr {
namespace {

using test::counter;

// --- the GLSL mirror ---------------------------------------------------------------------

class HaptIsoShadeGLTest : public BackendGLTest {};

TEST_P(HaptIsoShadeGLTest, ShadingAndCrossingMatchCpp) {
  struct Case {
    IsoSurface iso;
    Light light;
    glm::dvec3 gradient, toEye, toLight;
    glm::vec3 crossing;  // s0, s1, value
  };
  std::vector<Case> cases;
  const glm::vec3 crossings[] = {{0, 1, 0},   {0, 1, 1},   {1, 0, 1},    {1, 0, 0},
                                 {0.5, 0.5, 0.5}, {0, 1, 0.5}, {1, 0, 0.5}, {0, 1, 2},
                                 {-1, -2, -2}, {-1, -2, -1}, {3, 3, 2},   {0, 1e-7f, 0}};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1), unit(0, 1), shine(1, 100);
  for (int n = 0; n < 400; ++n) {
    Case c;
    c.iso.color = {unit(rng), unit(rng), unit(rng)};
    c.iso.opacity = unit(rng);
    c.light.ambient = unit(rng);
    c.light.diffuse = unit(rng);
    c.light.specular = unit(rng);
    c.light.shininess = n % 7 == 0 ? 1.0 : shine(rng);
    c.gradient = n % 11 == 0 ? glm::dvec3(0.0) : glm::dvec3(u(rng), u(rng), u(rng)) * (n % 5 + 0.1);
    c.toEye = {u(rng), u(rng), u(rng)};
    c.toLight = n % 3 == 0 ? c.toEye * 2.0 : glm::dvec3(u(rng), u(rng), u(rng));
    c.crossing = n < 12 ? crossings[n] : glm::vec3(float(std::round(4 * u(rng)) / 4),
                                                   float(std::round(4 * u(rng)) / 4),
                                                   float(std::round(4 * u(rng)) / 4));
    cases.push_back(c);
  }
  std::vector<glm::vec4> in;
  for (const auto& c : cases) {
    in.emplace_back(glm::vec3(c.iso.color), float(c.iso.opacity));
    in.emplace_back(float(c.light.ambient), float(c.light.diffuse), float(c.light.specular),
                    float(c.light.shininess));
    in.emplace_back(glm::vec3(c.gradient), 0.f);
    in.emplace_back(glm::vec3(c.toEye), 0.f);
    in.emplace_back(glm::vec3(c.toLight), 0.f);
    in.emplace_back(c.crossing, 0.f);
  }
  Program p = Program::build({.vertex = "iso_shade_test.vert"});
  p.use();
  const std::vector<glm::vec4> r = test::runVertexKernel(in, cases.size(), 2);

  double worst = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    // the C++ on the float inputs the shader saw
    IsoSurface iso;
    iso.color = glm::dvec3(glm::vec3(c.iso.color));
    iso.opacity = double(float(c.iso.opacity));
    Light light;
    light.ambient = double(float(c.light.ambient));
    light.diffuse = double(float(c.light.diffuse));
    light.specular = double(float(c.light.specular));
    light.shininess = double(float(c.light.shininess));
    const glm::dvec4 want = shadeIsoSurface(iso, light, glm::dvec3(glm::vec3(c.gradient)),
                                            glm::dvec3(glm::vec3(c.toEye)),
                                            glm::dvec3(glm::vec3(c.toLight)));
    for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(double(r[2 * i][k]) - want[k]));
    EXPECT_EQ(r[2 * i + 1].x != 0.f,
              isoCrossed(double(c.crossing.x), double(c.crossing.y), double(c.crossing.z)))
        << i << ": " << c.crossing.x << " -> " << c.crossing.y << " at " << c.crossing.z;
  }
  std::printf("GLSL isoShade (%s): max abs difference %.2e over %zu cases\n", GetParam().c_str(),
              worst, cases.size());
  // float against double; the specular power (up to 100) amplifies the rounding of n·h
  EXPECT_LT(worst, 2e-5);
}

PTVR_INSTANTIATE_BACKENDS(HaptIsoShadeGLTest);

// --- images against a per-pixel composition ----------------------------------------------

constexpr int kSize = 64;

struct ExpectedPixel {
  glm::dvec4 rgba{0.0};
  bool ambiguous = false;  // a crossing or a cell boundary within rounding of the ray
};

// The front-to-back composition along one ray (see the file comment). `tau` and
// `colour` are the constant volume (ignored when !volume).
ExpectedPixel composeRay(const Scene& scene, const std::vector<glm::vec3>& gradients, const Ray& ray,
                         double tau, glm::dvec3 colour) {
  const TetMesh& mesh = *scene.mesh;
  const auto& values = mesh.arrays[scene.array].values;
  struct Event {
    double t;
    glm::dvec4 surface;
  };
  std::vector<Event> hits;
  double tIn = 1e300, tOut = -1e300;
  bool ambiguous = false;
  double range = 0;
  for (float v : values) range = std::max(range, std::abs(double(v)));
  const double eps = 1e-5 * (range + 1);
  for (const Tet& tet : mesh.tets) {
    glm::dvec3 x[4];
    double s[4];
    for (int k = 0; k < 4; ++k) {
      x[k] = mesh.worldPosition(tet[k]);
      s[k] = values[tet[k]];
    }
    // barycentric weights w(p) = B·(p − x0) for vertices 1..3
    const glm::dmat3 e(x[1] - x[0], x[2] - x[0], x[3] - x[0]);
    const glm::dmat3 b = glm::inverse(e);
    const glm::dvec3 wo = b * (ray.origin - x[0]), wd = b * ray.direction;
    double t0 = ray.tNear, t1 = ray.tFar, margin = 1e300;
    // weights along the ray: w_k(t) = wo_k + t·wd_k for k = 1..3, w_0 = 1 − Σ
    const double o[4] = {1 - wo.x - wo.y - wo.z, wo.x, wo.y, wo.z};
    const double d[4] = {-wd.x - wd.y - wd.z, wd.x, wd.y, wd.z};
    for (int k = 0; k < 4; ++k) {
      if (d[k] > 0) t0 = std::max(t0, -o[k] / d[k]);
      else if (d[k] < 0) t1 = std::min(t1, -o[k] / d[k]);
      else if (o[k] < 0) t1 = -1e300;
    }
    if (!(t1 > t0)) continue;
    // the ray's distance in weights from the cell's other faces: small means an edge
    for (int k = 0; k < 4; ++k) margin = std::min({margin, o[k] + d[k] * (0.5 * (t0 + t1))});
    if (margin < 1e-4 || t1 - t0 < 1e-4) ambiguous = true;
    tIn = std::min(tIn, t0);
    tOut = std::max(tOut, t1);
    auto scalarAt = [&](double t) {
      double sum = 0;
      for (int k = 0; k < 4; ++k) sum += (o[k] + d[k] * t) * s[k];
      return sum;
    };
    const double s0 = scalarAt(t0), s1 = scalarAt(t1);
    for (const IsoSurface& iso : scene.isoSurfaces) {
      if (std::abs(iso.value - s0) < eps || std::abs(iso.value - s1) < eps) ambiguous = true;
      if (!isoCrossed(s0, s1, iso.value)) continue;
      const double u = (iso.value - s0) / (s1 - s0);
      const double t = t0 + u * (t1 - t0);
      glm::dvec3 g(0.0);
      for (int k = 0; k < 4; ++k) g += (o[k] + d[k] * t) * glm::dvec3(gradients[tet[k]]);
      const glm::dvec3 p = ray.origin + t * ray.direction;
      const glm::dvec3 toEye = -ray.direction;
      const glm::dvec3 toLight = scene.light.headlight ? toEye : scene.light.position - p;
      hits.push_back({t, shadeIsoSurface(iso, scene.light, g, toEye, toLight)});
    }
  }
  ExpectedPixel out;
  out.ambiguous = ambiguous;
  if (!(tOut > tIn)) return out;
  std::stable_sort(hits.begin(), hits.end(), [](const Event& a, const Event& b) { return a.t < b.t; });
  glm::dvec4 acc(0.0);
  double t = tIn;
  auto addVolume = [&](double until) {
    if (!scene.volume) return;
    const double alpha = 1 - std::exp(-tau * (until - t));
    acc += (1 - acc.a) * glm::dvec4(colour * alpha, alpha);
  };
  for (const Event& h : hits) {
    addVolume(h.t);
    acc += (1 - acc.a) * h.surface;
    t = h.t;
  }
  addVolume(tOut);
  out.rgba = acc;
  return out;
}

struct ImageErrors {
  double maxAbs = 0;  // over the unambiguous pixels
  int bad = 0;        // unambiguous pixels off by more than the tolerance
  int compared = 0, covered = 0, nan = 0;
};

ImageErrors compareImage(const ImageRGBA& img, const Scene& scene, double tau, glm::dvec3 colour,
                         double tolerance) {
  const auto& gradients = scene.mesh->vertexGradients(scene.array);
  ImageErrors e;
  for (int j = 0; j < img.height; ++j)
    for (int i = 0; i < img.width; ++i) {
      const ExpectedPixel want =
          composeRay(scene, gradients, scene.camera.pixelRay(i, j, img.width, img.height), tau, colour);
      const float* p = img.at(i, j);
      for (int c = 0; c < 4; ++c)
        if (!std::isfinite(p[c])) ++e.nan;
      if (want.rgba.a > 0) ++e.covered;
      if (want.ambiguous) continue;
      ++e.compared;
      double worst = 0;
      for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(double(p[c]) - want.rgba[c]));
      e.maxAbs = std::max(e.maxAbs, worst);
      if (worst > tolerance) ++e.bad;
    }
  return e;
}

Scene makeScene(const TetMesh& mesh, bool parallel) {
  Scene s;
  s.mesh = &mesh;
  s.camera = Camera::reset(mesh.bounds());
  s.camera.azimuth(35);
  s.camera.elevation(25);
  s.camera.orthogonalizeViewUp();
  s.camera.parallel = parallel;
  s.camera.resetClippingRange(mesh.bounds());
  s.width = s.height = kSize;
  return s;
}

// A cube of 2³ Kuhn cells with s = a·x: the iso-surfaces are planes.
TetMesh linearBlock(glm::dvec3 a) {
  TetMesh m = ptvr::testing::kuhnGrid(2, 2, 2, 0.5);
  for (std::size_t v = 0; v < m.vertexCount(); ++v)
    m.arrays[0].values[v] = float(glm::dot(a, m.worldPosition(std::uint32_t(v))));
  return m;
}

// s = |x − c|², whose vertex gradients differ from cell to cell: the normal's barycentric
// interpolation matters.
TetMesh quadraticBlock() {
  TetMesh m = ptvr::testing::kuhnGrid(3, 3, 3, 1.0 / 3.0);
  for (std::size_t v = 0; v < m.vertexCount(); ++v) {
    const glm::dvec3 x = m.worldPosition(std::uint32_t(v)) - glm::dvec3(0.4, 0.45, 0.5);
    m.arrays[0].values[v] = float(glm::dot(x, x));
  }
  return m;
}


const char* modeName(HaptInterpolation m) { return valueName(m).data(); }  // a literal: terminated

class HaptIsoGLTest : public ::testing::TestWithParam<std::string> {
protected:
  ImageRGBA render(const Scene& scene, HaptInterpolation mode, FrameStats* statsOut = nullptr) {
    HaptRenderer renderer({.backend = GetParam(), .interpolation = mode});
    FrameStats stats;
    ImageRGBA img = renderer.render(scene, stats);
    if (statsOut) *statsOut = stats;
    return img;
  }
  // Renders and compares; `what` names the case in the printed summary.
  void check(const char* what, const Scene& scene, HaptInterpolation mode, double tau,
             glm::dvec3 colour, double tolerance = 2e-3, int allowedBad = 2) {
    const ImageRGBA img = render(scene, mode);
    const ImageErrors e = compareImage(img, scene, tau, colour, tolerance);
    std::printf("%s (%s, %s, %s): %d px covered, %d compared, max abs %.2e, %d over %.0e\n", what,
                GetParam().c_str(), modeName(mode), scene.camera.parallel ? "ortho" : "perspective",
                e.covered, e.compared, e.maxAbs, e.bad, tolerance);
    EXPECT_EQ(e.nan, 0) << what;
    EXPECT_GT(e.covered, kSize * kSize / 10) << what;
    EXPECT_GT(e.compared, kSize * kSize * 8 / 10) << what;
    EXPECT_LE(e.bad, allowedBad) << what;
  }
};

const HaptInterpolation kModes[] = {HaptInterpolation::Exact, HaptInterpolation::Hapt};

// Volume off, one opaque surface: exactly the shaded colour where the plane lies inside
// the cube, nothing elsewhere.
TEST_P(HaptIsoGLTest, PlaneAloneIsTheShadedColour) {
  const TetMesh mesh = linearBlock({1.0, 0.6, -0.3});
  Scene scene = makeScene(mesh, true);
  scene.volume = false;
  scene.isoSurfaces = {{0.55, {0.9, 0.5, 0.2}, 1.0}};
  for (HaptInterpolation mode : kModes) check("plane alone", scene, mode, 0, glm::dvec3(0), 1e-4, 0);
  // a point light, whose direction varies over the plane
  scene.light.headlight = false;
  scene.light.position = {2.0, 1.5, -1.0};
  for (HaptInterpolation mode : kModes) check("plane alone, point light", scene, mode, 0, glm::dvec3(0), 1e-4, 0);
}

// The plane inside a translucent volume, and three translucent surfaces in the same
// cells: the composition order matters (different colours and opacities).
TEST_P(HaptIsoGLTest, SurfacesCompositeInRayOrderWithTheVolume) {
  const TetMesh mesh = linearBlock({1.0, 0.6, -0.3});
  Scene scene = makeScene(mesh, true);
  const double tau = 1.2;
  const glm::dvec3 colour(0.2, 0.4, 1.0);
  scene.tf = TransferFunction({{-10, colour, tau}, {10, colour, tau}}, 1.0);
  scene.isoSurfaces = {{0.55, {0.9, 0.5, 0.2}, 0.7}};
  for (HaptInterpolation mode : kModes) check("plane in volume", scene, mode, tau, colour);
  // given out of order: the renderer sorts them; 0.40 and 0.48 lie 0.08 apart, inside
  // one cell for many rays
  scene.isoSurfaces = {{0.48, {0.1, 0.9, 0.1}, 0.5}, {0.40, {1.0, 0.1, 0.1}, 0.6},
                       {0.56, {1.0, 1.0, 1.0}, 0.4}};
  for (HaptInterpolation mode : kModes) check("three surfaces in volume", scene, mode, tau, colour);
  scene.volume = false;
  for (HaptInterpolation mode : kModes) check("three surfaces alone", scene, mode, 0, glm::dvec3(0));
}

// Normals from barycentrically interpolated vertex gradients of a curved field, in
// perspective too (exact mode).
TEST_P(HaptIsoGLTest, CurvedSurfaceMatchesBarycentricNormals) {
  const TetMesh mesh = quadraticBlock();
  Scene scene = makeScene(mesh, true);
  scene.volume = false;
  scene.isoSurfaces = {{0.12, {0.95, 0.95, 0.95}, 1.0}, {0.3, {1.0, 0.6, 0.2}, 0.5}};
  for (HaptInterpolation mode : kModes) check("curved surfaces", scene, mode, 0, glm::dvec3(0));
  scene.camera.parallel = false;
  check("curved surfaces", scene, HaptInterpolation::Exact, 0, glm::dvec3(0));
  const double tau = 0.8;
  const glm::dvec3 colour(1.0, 0.8, 0.6);
  scene.tf = TransferFunction({{-10, colour, tau}, {10, colour, tau}}, 1.0);
  scene.volume = true;
  check("curved surfaces in volume", scene, HaptInterpolation::Exact, tau, colour);
}

// An iso-value outside the data range changes nothing, pixel for pixel.
TEST_P(HaptIsoGLTest, ValueOutsideTheRangeDrawsNothing) {
  const TetMesh mesh = linearBlock({1.0, 0.6, -0.3});
  Scene scene = makeScene(mesh, true);
  const glm::dvec3 colour(0.2, 0.4, 1.0);
  scene.tf = TransferFunction({{0.0, colour, 0.2}, {0.6, colour, 2.0}, {1.0, colour, 0.5}}, 1.0);
  for (HaptInterpolation mode : kModes) {
    const ImageRGBA plain = render(scene, mode);
    Scene withIso = scene;
    withIso.isoSurfaces = {{5.0, {1, 0, 0}, 1.0}, {-5.0, {0, 1, 0}, 1.0}};
    FrameStats stats;
    const ImageRGBA iso = render(withIso, mode, &stats);
    EXPECT_EQ(counter(stats, counter::kIsoSurfaces), 2.0);
    EXPECT_EQ(plain.pixels, iso.pixels) << modeName(mode);
    // volume off: nothing at all, and every cell culled
    withIso.volume = false;
    const ImageRGBA none = render(withIso, mode, &stats);
    EXPECT_EQ(counter(stats, counter::kCellsDrawn), 0.0);
    for (float v : none.pixels) ASSERT_EQ(v, 0.f);
  }
}

// An iso-value exactly at vertex values: each ray meets the surface once (no double hits
// at shared faces or vertices, no cracks), as for a slightly perturbed value.
TEST_P(HaptIsoGLTest, ValueAtVerticesHitsOnce) {
  // s = x + 2y + 4z on a grid of step 0.5: vertex values are multiples of 0.5, and 1.5
  // is the value of several vertices inside the cube
  const TetMesh mesh = linearBlock({1.0, 2.0, 4.0});
  Scene scene = makeScene(mesh, true);
  scene.volume = false;
  const double opacity = 0.5;
  for (HaptInterpolation mode : kModes) {
    scene.isoSurfaces = {{1.5, {0.9, 0.9, 0.2}, opacity}};
    const ImageRGBA exact = render(scene, mode);
    scene.isoSurfaces[0].value = 1.5 + 1e-4;
    const ImageRGBA perturbed = render(scene, mode);
    int differ = 0, covered = 0;
    float maxAlpha = 0;
    for (std::size_t p = 0; p < exact.pixels.size(); p += 4) {
      maxAlpha = std::max(maxAlpha, exact.pixels[p + 3]);
      covered += exact.pixels[p + 3] > 0 ? 1 : 0;
      double d = 0;
      for (int c = 0; c < 4; ++c) d = std::max(d, double(std::abs(exact.pixels[p + c] - perturbed.pixels[p + c])));
      differ += d > 1e-3 ? 1 : 0;
    }
    std::printf("iso at vertex values (%s, %s): %d px covered, %d differ from the perturbed value, "
                "max alpha %.6f\n", GetParam().c_str(), modeName(mode), covered, differ, maxAlpha);
    EXPECT_GT(covered, kSize * kSize / 10);
    EXPECT_LE(maxAlpha, float(opacity) + 1e-6f);  // a double hit would give 0.75
    EXPECT_LE(differ, 2);                         // the silhouette moves by 1e-4 at most
  }
  // and against the composition, on a single tetrahedron whose vertex values include it
  TetMesh tet;
  tet.setWorldPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.3, 1}});
  tet.tets = {{0, 1, 2, 3}};
  tet.arrays = {{"s", {0.f, 1.f, 2.f, 3.f}}};
  Scene one = makeScene(tet, true);
  one.volume = false;
  one.isoSurfaces = {{1.0, {1, 0, 0}, 0.5}, {2.0, {0, 1, 0}, 0.5}};
  for (HaptInterpolation mode : kModes) check("single tet, iso at vertices", one, mode, 0, glm::dvec3(0));
}

// The visible set follows the iso-values: a transparent volume shows only the cells that
// hold one, and changing the values re-culls.
TEST_P(HaptIsoGLTest, CullingFollowsTheIsoValues) {
  const TetMesh mesh = linearBlock({1.0, 0.6, -0.3});
  Scene scene = makeScene(mesh, true);
  scene.tf = TransferFunction({{-10, glm::dvec3(1), 0.0}, {10, glm::dvec3(1), 0.0}}, 1.0);
  HaptRenderer renderer({.backend = GetParam()});
  FrameStats stats;
  (void)renderer.render(scene, stats);
  EXPECT_EQ(counter(stats, counter::kCellsDrawn), 0.0);
  scene.isoSurfaces = {{0.55, {1, 1, 1}, 1.0}};
  const ImageRGBA a = renderer.render(scene, stats);
  const double drawnA = counter(stats, counter::kCellsDrawn);
  EXPECT_GT(drawnA, 0.0);
  EXPECT_LT(drawnA, double(mesh.cellCount()));
  bool variantNoted = false;
  for (const auto& n : stats.notes) variantNoted = variantNoted || n.find(" iso 1") != std::string::npos;
  EXPECT_TRUE(variantNoted);
  scene.isoSurfaces[0].value = 0.1;
  const ImageRGBA b = renderer.render(scene, stats);
  EXPECT_NE(counter(stats, counter::kCellsDrawn), drawnA);
  EXPECT_NE(a.pixels, b.pixels);
  const ImageErrors e = compareImage(b, scene, 0, glm::dvec3(0), 2e-3);
  EXPECT_LE(e.bad, 2);
}

// A scene without iso-values loads no gradients and gets the plain variant; with them the
// gradients go up once, and again only for a new revision of the array.
TEST_P(HaptIsoGLTest, GradientsOnlyWhenAsked) {
  TetMesh mesh = linearBlock({1.0, 0.6, -0.3});
  Scene scene = makeScene(mesh, true);
  scene.tf = TransferFunction({{-10, glm::dvec3(1), 0.5}, {10, glm::dvec3(1), 0.5}}, 1.0);
  HaptRenderer renderer({.backend = GetParam()});
  FrameStats stats;
  auto variantNote = [&] {
    for (const auto& n : stats.notes)
      if (n.rfind("shader variant:", 0) == 0) return n;
    return std::string();
  };
  (void)renderer.render(scene, stats);
  EXPECT_EQ(counter(stats, counter::kGradientBytesUploaded), 0.0);
  EXPECT_EQ(counter(stats, counter::kIsoSurfaces), 0.0);
  EXPECT_EQ(variantNote().find("iso"), std::string::npos) << variantNote();
  scene.isoSurfaces = {{0.55, {1, 1, 1}, 1.0}, {0.3, {1, 0, 0}, 0.5}};
  stats = {};
  (void)renderer.render(scene, stats);
  EXPECT_EQ(counter(stats, counter::kGradientBytesUploaded), double(mesh.vertexCount() * 16));
  EXPECT_NE(variantNote().find(" iso 2"), std::string::npos) << variantNote();
  stats = {};
  (void)renderer.render(scene, stats);
  EXPECT_EQ(counter(stats, counter::kGradientBytesUploaded), 0.0);
  for (auto& v : mesh.arrays[0].values) v *= 2.f;  // a new time step
  ++mesh.arrays[0].revision;
  stats = {};
  (void)renderer.render(scene, stats);
  EXPECT_EQ(counter(stats, counter::kGradientBytesUploaded), double(mesh.vertexCount() * 16));
  scene.volume = false;
  stats = {};
  (void)renderer.render(scene, stats);
  EXPECT_NE(variantNote().find("no-volume"), std::string::npos) << variantNote();
}

INSTANTIATE_TEST_SUITE_P(Backends, HaptIsoGLTest, ::testing::ValuesIn(headlessBackends()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace ptvr
