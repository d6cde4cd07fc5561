// The reference renderer's iso-surfaces against closed forms: a linear field in one
// tetrahedron has a plane for its iso-surface and a constant gradient, so every pixel is
// the shading of a known point, composited with the exactly known volume in front of and
// behind it. Tolerances are per channel on premultiplied RGBA; the scalars are stored as
// float, which moves the plane by ~1e-7 and tilts the gradient by as little.
#include "reference/ReferenceRenderer.h"
#include "../common/StatsChecks.h"
#include "../common/TestScene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include "TestMeshes.h"
#include "core/IsoSurface.h"
#include "render/Counters.h"

namespace ptvr {
namespace {

using test::counter;

using reference::test::clipRay;
using reference::test::cubeGridMesh;
using reference::test::meshFrom;
using reference::test::tetPlanes;

const std::array<glm::dvec3, 4> kTet{glm::dvec3(0.1, -0.2, 0.0), glm::dvec3(1.3, 0.1, 0.2),
                                     glm::dvec3(0.3, 1.1, -0.1), glm::dvec3(0.5, 0.3, 1.2)};
// s = a·p + c over the tetrahedron: values in about [0.05, 1.0].
const glm::dvec3 kA(0.6, 0.25, 0.35);
constexpr double kC = 0.1;

double linearField(const glm::dvec3& p) { return glm::dot(kA, p) + kC; }

TetMesh linearTet() { return meshFrom({kTet.begin(), kTet.end()}, {{0, 1, 2, 3}}, linearField); }

ImageRGBA render(const Scene& s, FrameStats* statsOut = nullptr) {
  RendererOptions options;
  options.threads = 2;
  FrameStats stats;
  ImageRGBA img = ReferenceRenderer(options).render(s, stats);
  if (statsOut) *statsOut = stats;
  return img;
}


Scene tetScene(const TetMesh& mesh, bool parallel) {
  Scene s;
  s.mesh = &mesh;
  s.width = s.height = 40;
  s.camera = Camera::reset(mesh.bounds());
  s.camera.azimuth(25);
  s.camera.elevation(-15);
  s.camera.orthogonalizeViewUp();
  s.camera.parallel = parallel;
  s.camera.resetClippingRange(mesh.bounds());
  s.tf = TransferFunction({{0.0, {0.2, 0.6, 0.9}, 0.8}, {1.0, {0.2, 0.6, 0.9}, 0.8}}, 0.5);
  return s;
}

// Barycentric coordinates of p in kTet; the smallest tells how far inside p is.
double minBarycentric(const glm::dvec3& p) {
  const glm::dmat3 m(kTet[1] - kTet[0], kTet[2] - kTet[0], kTet[3] - kTet[0]);
  const glm::dvec3 w = glm::inverse(m) * (p - kTet[0]);
  return std::min({1 - w.x - w.y - w.z, w.x, w.y, w.z});
}

struct PlaneHit {
  bool inside = false;  // well inside the tetrahedron (not within 1e-4 of a face)
  bool nearFace = false;
  double t = 0;
};

PlaneHit hitPlane(const Ray& r, double value) {
  PlaneHit h;
  h.t = (value - kC - glm::dot(kA, r.origin)) / glm::dot(kA, r.direction);
  if (h.t < r.tNear || h.t > r.tFar) return h;
  const double b = minBarycentric(r.origin + h.t * r.direction);
  h.nearFace = std::abs(b) < 1e-4;
  h.inside = b >= 1e-4;
  return h;
}

glm::dvec3 toLightAt(const Light& light, const Ray& r, double t) {
  return light.headlight ? -r.direction : light.position - (r.origin + t * r.direction);
}

double maxChannelError(const float* got, const glm::dvec4& want) {
  double e = 0;
  for (int k = 0; k < 4; ++k) e = std::max(e, std::abs(double(got[k]) - want[k]));
  return e;
}

// An opaque plane, surfaces only: each pixel is exactly the Blinn–Phong colour of its hit,
// under a headlight (parallel and perspective) and a point light.
TEST(ReferenceIsoTest, PlaneInATetrahedronMatchesClosedForm) {
  const TetMesh mesh = linearTet();
  const IsoSurface iso{0.55, {0.9, 0.5, 0.2}, 1.0};
  for (bool parallel : {true, false})
    for (bool headlight : {true, false}) {
      Scene s = tetScene(mesh, parallel);
      s.volume = false;
      s.isoSurfaces = {iso};
      s.light.headlight = headlight;
      s.light.position = {2.0, 3.0, -1.5};
      FrameStats stats;
      const ImageRGBA img = render(s, &stats);
      double worst = 0;
      int covered = 0;
      for (int j = 0; j < s.height; ++j)
        for (int i = 0; i < s.width; ++i) {
          const Ray r = s.camera.pixelRay(i, j, s.width, s.height);
          const PlaneHit h = hitPlane(r, iso.value);
          if (h.nearFace) continue;
          glm::dvec4 want(0.0);
          if (h.inside) {
            ++covered;
            want = shadeIsoSurface(iso, s.light, kA, -r.direction, toLightAt(s.light, r, h.t));
          }
          worst = std::max(worst, maxChannelError(img.at(i, j), want));
        }
      EXPECT_LE(worst, 1e-5) << "parallel " << parallel << " headlight " << headlight;
      EXPECT_GT(covered, 40);
      EXPECT_GE(counter(stats, counter::kIsoHits), covered);
      EXPECT_EQ(counter(stats, counter::kPieces), 0) << "volume off integrates nothing";
    }
}

// A translucent plane inside a constant volume: front volume, surface, back volume, each
// from the analytic chord split at the plane.
TEST(ReferenceIsoTest, TranslucentPlaneSplitsTheVolumeIntegral) {
  const TetMesh mesh = linearTet();
  const IsoSurface iso{0.45, {1.0, 0.3, 0.6}, 0.4};
  const glm::dvec3 colour(0.2, 0.6, 0.9);
  const double tau = 0.8 / 0.5;
  for (bool parallel : {true, false}) {
    Scene s = tetScene(mesh, parallel);
    s.isoSurfaces = {iso};
    const ImageRGBA img = render(s);
    double worst = 0;
    int covered = 0;
    for (int j = 0; j < s.height; ++j)
      for (int i = 0; i < s.width; ++i) {
        const Ray r = s.camera.pixelRay(i, j, s.width, s.height);
        const PlaneHit h = hitPlane(r, iso.value);
        if (h.nearFace) continue;
        const auto [t0, t1] = clipRay(r, tetPlanes(kTet));
        glm::dvec4 want(0.0);
        if (t1 > t0) {
          const double tSplit = h.inside ? h.t : t1;
          const double aFront = -std::expm1(-tau * (tSplit - t0));
          const double aBack = -std::expm1(-tau * (t1 - tSplit));
          glm::dvec3 rgb = colour * aFront;
          double transmittance = 1 - aFront;
          if (h.inside) {
            ++covered;
            const glm::dvec4 c = shadeIsoSurface(iso, s.light, kA, -r.direction, -r.direction);
            rgb += transmittance * glm::dvec3(c);
            transmittance *= 1 - c.a;
          }
          rgb += transmittance * colour * aBack;
          transmittance *= 1 - aBack;
          want = glm::dvec4(rgb, 1 - transmittance);
        }
        worst = std::max(worst, maxChannelError(img.at(i, j), want));
      }
    EXPECT_LE(worst, 1e-5) << "parallel " << parallel;
    EXPECT_GT(covered, 40);
  }
}

// Three translucent planes (and a fourth with the value of the second) inside one cell:
// composited in the order the ray meets them, which flips with the ray's direction
// relative to the gradient; equal values keep the scene's order.
TEST(ReferenceIsoTest, SeveralSurfacesInOneSegmentInRayOrder) {
  const TetMesh mesh = linearTet();
  const std::vector<IsoSurface> surfaces{{0.7, {1, 0, 0}, 0.5},
                                         {0.3, {0, 1, 0}, 0.6},
                                         {0.5, {0, 0, 1}, 0.3},
                                         {0.3, {1, 1, 0}, 0.25}};
  for (double azimuth : {25.0, 205.0}) {  // both signs of d·a
    Scene s = tetScene(mesh, true);
    s.camera.azimuth(azimuth - 25);
    s.camera.orthogonalizeViewUp();
    s.camera.resetClippingRange(mesh.bounds());
    s.volume = false;
    s.isoSurfaces = surfaces;
    FrameStats stats;
    const ImageRGBA img = render(s, &stats);
    double worst = 0;
    int hits = 0;
    for (int j = 0; j < s.height; ++j)
      for (int i = 0; i < s.width; ++i) {
        const Ray r = s.camera.pixelRay(i, j, s.width, s.height);
        std::vector<std::pair<double, std::size_t>> order;
        bool skip = false;
        for (std::size_t k = 0; k < surfaces.size(); ++k) {
          const PlaneHit h = hitPlane(r, surfaces[k].value);
          skip = skip || h.nearFace;
          if (h.inside) order.emplace_back(h.t, k);
        }
        if (skip) continue;
        std::stable_sort(order.begin(), order.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        glm::dvec3 rgb(0.0);
        double transmittance = 1;
        for (const auto& [t, k] : order) {
          const glm::dvec4 c = shadeIsoSurface(surfaces[k], s.light, kA, -r.direction, -r.direction);
          rgb += transmittance * glm::dvec3(c);
          transmittance *= 1 - c.a;
          ++hits;
        }
        worst = std::max(worst, maxChannelError(img.at(i, j), glm::dvec4(rgb, 1 - transmittance)));
      }
    EXPECT_LE(worst, 1e-5) << "azimuth " << azimuth;
    EXPECT_GT(hits, 200);
    EXPECT_GE(counter(stats, counter::kIsoHits), hits);
  }
}

// s = x on a Kuhn grid with vertices on x = 0.5: the surface passes through vertices,
// edges and faces. Rays along the grid lines (pixel centres on them, parallel to x) go
// through those vertices; tilted and perspective rays cross faces and edges. A
// surface of opacity ½ hit twice would give α = ¾.
TEST(ReferenceIsoTest, IsoValueAtVertexValuesIsHitOnce) {
  const TetMesh mesh = cubeGridMesh({4, 4, 4}, {0, 0, 0}, 0.25, [](int, int, int) { return true; },
                                    [](const glm::dvec3& p) { return p.x; });
  const IsoSurface iso{0.5, {1, 1, 1}, 0.5};
  {
    Scene s;
    s.mesh = &mesh;
    s.width = s.height = 9;
    s.camera.parallel = true;
    s.camera.position = {5, 0.5, 0.5};
    s.camera.focalPoint = {0.5, 0.5, 0.5};
    s.camera.viewUp = {0, 0, 1};
    s.camera.parallelScale = 9 * 0.25 / 2;  // pixel pitch 0.25: centres on the grid lines
    s.camera.nearClip = 1;
    s.camera.farClip = 10;
    s.volume = false;
    s.isoSurfaces = {iso};
    const ImageRGBA img = render(s);
    for (int j = 0; j < 9; ++j)
      for (int i = 0; i < 9; ++i) {
        const double y = 0.5 + (i - 4) * 0.25, z = 0.5 + (4 - j) * 0.25;
        if (y == 0 || y == 1 || z == 0 || z == 1) continue;  // silhouette: either is right
        const bool inside = y > 0 && y < 1 && z > 0 && z < 1;
        EXPECT_NEAR(img.at(i, j)[3], inside ? 0.5 : 0.0, 1e-12) << "y=" << y << " z=" << z;
      }
  }
  for (bool parallel : {true, false})
    for (double azimuth : {0.0, 180.0}) {  // x decreasing and increasing along the rays
      Scene s;
      s.mesh = &mesh;
      s.width = s.height = 48;
      s.camera = Camera::reset(mesh.bounds());
      s.camera.azimuth(60 + azimuth);
      s.camera.elevation(25);
      s.camera.orthogonalizeViewUp();
      s.camera.parallel = parallel;
      s.camera.resetClippingRange(mesh.bounds());
      s.volume = false;
      s.isoSurfaces = {iso};
      const ImageRGBA img = render(s);
      int covered = 0, wrong = 0;
      for (int j = 0; j < s.height; ++j)
        for (int i = 0; i < s.width; ++i) {
          const Ray r = s.camera.pixelRay(i, j, s.width, s.height);
          const double t = (0.5 - r.origin.x) / r.direction.x;
          const glm::dvec3 p = r.origin + t * r.direction;
          const double edge = std::min({p.y, 1 - p.y, p.z, 1 - p.z});
          if (std::abs(edge) < 1e-6) continue;
          const double want = edge > 0 ? 0.5 : 0.0;
          if (want > 0) ++covered;
          if (std::abs(img.at(i, j)[3] - want) > 1e-12) ++wrong;
        }
      EXPECT_EQ(wrong, 0) << "parallel " << parallel << " azimuth " << azimuth;
      EXPECT_GT(covered, 300);
    }
}

// A curved surface (s = |p − c|² on a Kuhn grid), opaque, under a point light: the vertex
// gradients differ from vertex to vertex, so the shading checks the barycentric
// interpolation at the hit. The expected pixel comes from a brute-force search over every
// cell (ray clipped to the cell's planes, scalar and barycentric coordinates by a 3×3
// solve), which shares nothing with the walk.
TEST(ReferenceIsoTest, CurvedSurfaceShadingMatchesBruteForce) {
  const glm::dvec3 centre(0.1, -0.2, 0.15);
  const TetMesh mesh = cubeGridMesh({3, 3, 3}, {-1.5, -1.5, -1.5}, 1.0, [](int, int, int) { return true; },
                                    [&](const glm::dvec3& p) { return glm::dot(p - centre, p - centre); });
  const IsoSurface iso{1.1, {0.8, 0.7, 0.3}, 1.0};
  Scene s = test::turnedScene(mesh, 32, 35, 25);
  s.volume = false;
  s.isoSurfaces = {iso};
  s.light.headlight = false;
  s.light.position = {3.0, 4.0, 5.0};
  const ImageRGBA img = render(s);
  const auto& gradients = mesh.vertexGradients(0);
  const auto& values = mesh.arrays[0].values;
  double worst = 0;
  int covered = 0;
  for (int j = 0; j < s.height; ++j)
    for (int i = 0; i < s.width; ++i) {
      const Ray r = s.camera.pixelRay(i, j, s.width, s.height);
      double best = 1e300;
      glm::dvec3 gradient(0.0);
      bool ambiguous = false;
      for (const auto& t : mesh.tets) {
        std::array<glm::dvec3, 4> v;
        for (int k = 0; k < 4; ++k) v[k] = mesh.worldPosition(t[k]);
        const auto [t0, t1] = clipRay(r, tetPlanes(v));
        if (!(t1 > t0)) continue;
        const glm::dmat3 m(v[1] - v[0], v[2] - v[0], v[3] - v[0]);
        const glm::dmat3 inv = glm::inverse(m);
        auto bary = [&](double at) {
          const glm::dvec3 w = inv * (r.origin + at * r.direction - v[0]);
          return glm::dvec4(1 - w.x - w.y - w.z, w.x, w.y, w.z);
        };
        auto scalar = [&](const glm::dvec4& b) {
          double x = 0;
          for (int k = 0; k < 4; ++k) x += b[k] * values[t[k]];
          return x;
        };
        const double sa = scalar(bary(t0)), sb = scalar(bary(t1));
        if (!isoCrossed(sa, sb, iso.value)) continue;
        const double th = t0 + (iso.value - sa) / (sb - sa) * (t1 - t0);
        if (std::abs(th - best) < 1e-6) ambiguous = true;  // on a shared face: either cell
        if (th >= best) continue;
        best = th;
        const glm::dvec4 b = bary(th);
        gradient = glm::dvec3(0.0);
        for (int k = 0; k < 4; ++k) gradient += b[k] * glm::dvec3(gradients[t[k]]);
      }
      const float* p = img.at(i, j);
      if (best == 1e300) {
        worst = std::max(worst, double(p[3]));
        continue;
      }
      if (ambiguous) continue;
      ++covered;
      const glm::dvec4 want = shadeIsoSurface(iso, s.light, gradient, -r.direction,
                                              s.light.position - (r.origin + best * r.direction));
      worst = std::max(worst, maxChannelError(p, want));
    }
  EXPECT_LE(worst, 1e-5);
  EXPECT_GT(covered, 60);
}

// Values outside the data range (and at its maximum, which the half-open rule never
// reaches from inside) draw nothing: the image is bit-identical to the one without them.
TEST(ReferenceIsoTest, IsoOutsideTheRangeLeavesTheImageUnchanged) {
  const TetMesh mesh = cubeGridMesh({3, 2, 2}, {-1.5, -1, -1}, 1.0, [](int, int, int) { return true; },
                                    [](const glm::dvec3& p) { return 0.5 + 0.3 * p.x * p.y - 0.1 * p.z; });
  Scene s;
  s.mesh = &mesh;
  s.width = s.height = 32;
  s.camera = Camera::reset(mesh.bounds());
  s.camera.azimuth(30);
  s.camera.elevation(20);
  s.camera.orthogonalizeViewUp();
  s.camera.resetClippingRange(mesh.bounds());
  s.tf = TransferFunction({{0.0, {1, 0, 0}, 0.2}, {0.5, {0, 1, 0}, 1.5}, {1.0, {0, 0, 1}, 0.4}});
  const ImageRGBA plain = render(s);
  float hi = -1e30f;
  for (float v : mesh.arrays[0].values) hi = std::max(hi, v);
  s.isoSurfaces = {{-3.0, {1, 1, 1}, 1.0}, {5.0, {1, 0, 1}, 0.7}, {double(hi), {0, 1, 1}, 1.0}};
  FrameStats stats;
  const ImageRGBA withIso = render(s, &stats);
  EXPECT_EQ(counter(stats, counter::kIsoHits), 0);
  ASSERT_EQ(plain.pixels.size(), withIso.pixels.size());
  EXPECT_TRUE(plain.pixels == withIso.pixels);
  double sum = 0;
  for (float v : plain.pixels) sum += v;
  EXPECT_GT(sum, 1.0);
  // Surfaces only: nothing at all.
  s.volume = false;
  const ImageRGBA none = render(s);
  EXPECT_TRUE(std::all_of(none.pixels.begin(), none.pixels.end(), [](float v) { return v == 0; }));
}

}  // namespace
}  // namespace ptvr
