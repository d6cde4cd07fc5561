// The reference renderer against answers computed without it: analytic chord lengths for
// constant attenuation, closed forms for a linear field across a slab, and a brute-force
// march (point location only) for non-convex meshes. Tolerances are per channel on
// premultiplied RGBA.
#include "reference/ReferenceRenderer.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "TestMeshes.h"
#include "TestScenes.h"
#include "core/Error.h"
#include "reference/TetRayCaster.h"
#include "render/Counters.h"

namespace ptvr {
namespace {

using reference::test::boxPlanes;
using reference::test::clipRay;
using reference::test::cubeGridMesh;
using reference::test::cShapedMesh;
using reference::test::eyeInsideTheCubes;
using reference::test::eyeInsideTheRing;
using reference::test::ringMesh;
using reference::test::turnedSceneFor;
using reference::test::HalfSpace;
using reference::test::constantTf;
using reference::test::kColour;
using reference::test::peakTf;
using reference::test::sceneFor;

std::string formatError(double e) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", e);
  return buf;
}

ImageRGBA renderReference(const Scene& s, FrameStats* statsOut = nullptr) {
  RendererOptions options;
  options.threads = 2;
  ReferenceRenderer r(options);
  FrameStats stats;
  ImageRGBA img = r.render(s, stats);
  if (statsOut) *statsOut = stats;
  return img;
}

// Constant τ: α = 1 − e^{−τL}, premultiplied colour C·α, L the analytic chord.
double maxChordError(const Scene& s, const ImageRGBA& img, const std::vector<HalfSpace>& planes,
                     double tau, int* covered = nullptr) {
  double worst = 0;
  int n = 0;
  for (int j = 0; j < s.height; ++j)
    for (int i = 0; i < s.width; ++i) {
      const Ray r = s.camera.pixelRay(i, j, s.width, s.height);
      const auto [t0, t1] = clipRay(r, planes);
      const double L = std::max(0.0, t1 - t0);
      const double alpha = -std::expm1(-tau * L);
      if (L > 0) ++n;
      const float* p = img.at(i, j);
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(p[k] - kColour[k] * alpha));
      worst = std::max(worst, std::abs(p[3] - alpha));
    }
  if (covered) *covered = n;
  ::testing::Test::RecordProperty("max_abs_error_vs_chord", formatError(worst));
  return worst;
}

TEST(ReferenceRendererTest, SingleTetrahedronMatchesChordLengths) {
  const std::array<glm::dvec3, 4> v{glm::dvec3(0.1, -0.2, 0.0), glm::dvec3(1.3, 0.1, 0.2),
                                    glm::dvec3(0.3, 1.1, -0.1), glm::dvec3(0.5, 0.3, 1.2)};
  const TetMesh mesh = reference::test::meshFrom({v.begin(), v.end()}, {{0, 1, 2, 3}},
                                                 [](const glm::dvec3&) { return 0.5; });
  Scene s = sceneFor(mesh, constantTf(0.8, 0.5), 32, 32);
  s.camera.azimuth(25);
  s.camera.elevation(-15);
  s.camera.orthogonalizeViewUp();
  s.camera.resetClippingRange(mesh.bounds());
  const ImageRGBA img = renderReference(s);
  int covered = 0;
  EXPECT_LE(maxChordError(s, img, reference::test::tetPlanes(v), 0.8 / 0.5, &covered), 1e-5);
  EXPECT_GT(covered, 100);
}

TEST(ReferenceRendererTest, FiveTetCubeMatchesChordLengths) {
  std::vector<glm::dvec3> world;
  for (int b = 0; b < 8; ++b) world.push_back({b & 1 ? 1.0 : -1.0, b & 2 ? 1.0 : -1.0, b & 4 ? 1.0 : -1.0});
  const TetMesh mesh = reference::test::meshFrom(
      world, {{1, 2, 4, 7}, {0, 1, 2, 4}, {3, 1, 2, 7}, {5, 1, 4, 7}, {6, 2, 4, 7}},
      [](const glm::dvec3&) { return 0.5; });
  Scene s = sceneFor(mesh, constantTf(0.6, 1.0), 40, 32);
  s.camera.azimuth(33);
  s.camera.elevation(21);
  s.camera.orthogonalizeViewUp();
  s.camera.resetClippingRange(mesh.bounds());
  EXPECT_LE(maxChordError(s, renderReference(s), boxPlanes({-1, -1, -1}, {1, 1, 1}), 0.6), 1e-5);
}

TEST(ReferenceRendererTest, KuhnCubeGridMatchesChordLengths) {
  const TetMesh mesh = cubeGridMesh({3, 2, 2}, {-1.5, -1, -1}, 1.0, [](int, int, int) { return true; },
                                    [](const glm::dvec3&) { return 0.5; });
  Scene s = sceneFor(mesh, constantTf(0.9, 2.0), 40, 32);
  s.camera.azimuth(-40);
  s.camera.elevation(30);
  s.camera.orthogonalizeViewUp();
  s.camera.resetClippingRange(mesh.bounds());
  FrameStats stats;
  const ImageRGBA img = renderReference(s, &stats);
  EXPECT_LE(maxChordError(s, img, boxPlanes({-1.5, -1, -1}, {1.5, 1, 1}), 0.45), 1e-5);
  for (const auto& [name, value] : stats.counters)
    if (name == counter::kWalkFallbacks || name == counter::kWalkStepLimits || name == counter::kSkippedEntries) {
      EXPECT_EQ(value, 0) << name;
    }
}

TEST(ReferenceRendererTest, MeshFarFromTheOriginAndFarCamera) {
  const glm::dvec3 lo(1e6 - 1.5, -2e6 - 1, 5e5 - 1);
  const TetMesh mesh = cubeGridMesh({3, 2, 2}, lo, 1.0, [](int, int, int) { return true; },
                                    [](const glm::dvec3&) { return 0.5; });
  Scene s = sceneFor(mesh, constantTf(0.9, 2.0), 32, 24);
  s.camera.azimuth(-40);
  s.camera.elevation(30);
  s.camera.orthogonalizeViewUp();
  // Back the camera off 2000× and narrow the view to match.
  const glm::dvec3 dir = s.camera.position - s.camera.focalPoint;
  s.camera.position = s.camera.focalPoint + 2000.0 * dir;
  s.camera.viewAngle = 2 * std::atan(std::tan(15.0 * std::numbers::pi / 180) / 2000) * 180 / std::numbers::pi;
  s.camera.resetClippingRange(mesh.bounds());
  int covered = 0;
  EXPECT_LE(maxChordError(s, renderReference(s), boxPlanes(lo, lo + glm::dvec3(3, 2, 2)), 0.45, &covered), 1e-5);
  EXPECT_GT(covered, 200);
}

TEST(ReferenceRendererTest, InvertedCellsGiveTheSameImage) {
  TetMesh mesh = cubeGridMesh({2, 2, 2}, {-1, -1, -1}, 1.0, [](int, int, int) { return true; },
                              [](const glm::dvec3& p) { return 0.5 + 0.4 * p.x * p.y - 0.1 * p.z; });
  const TransferFunction tf({{0.0, {1, 0, 0}, 0.2}, {0.5, {0, 1, 0}, 1.5}, {1.0, {0, 0, 1}, 0.4}});
  Scene s = sceneFor(mesh, tf, 24, 24);
  s.camera.azimuth(20);
  s.camera.elevation(10);
  s.camera.orthogonalizeViewUp();
  const ImageRGBA a = renderReference(s);
  for (std::size_t c = 0; c < mesh.tets.size(); c += 2) std::swap(mesh.tets[c][0], mesh.tets[c][1]);
  mesh.invalidate();
  const ImageRGBA b = renderReference(s);
  double worst = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, double(std::abs(a.pixels[i] - b.pixels[i])));
  EXPECT_LE(worst, 1e-6);
}

TEST(ReferenceRendererTest, RaysAlongEdgesAndThroughVerticesDoNotLeak) {
  // Parallel rays along -z whose pixel centres sit exactly on the grid lines x, y ∈ {−½, 0, ½}:
  // every edge test along them is an exact tie.
  const TetMesh mesh = cubeGridMesh({4, 4, 4}, {-1, -1, -1}, 0.5, [](int, int, int) { return true; },
                                    [](const glm::dvec3&) { return 0.5; });
  Scene s = sceneFor(mesh, constantTf(0.7, 1.0), 9, 9);
  s.camera.parallel = true;
  s.camera.position = {0, 0, 5};
  s.camera.focalPoint = {0, 0, 0};
  s.camera.viewUp = {0, 1, 0};
  s.camera.parallelScale = 9.0 / 4.0;
  s.camera.nearClip = 1;
  s.camera.farClip = 10;
  const ImageRGBA img = renderReference(s);
  const double alpha = -std::expm1(-0.7 * 2.0);
  for (int j = 0; j < 9; ++j)
    for (int i = 0; i < 9; ++i) {
      const double x = (i - 4) * 0.5, y = (4 - j) * 0.5;
      if (std::abs(x) == 1 || std::abs(y) == 1) continue;  // on the silhouette: either is right
      const double expected = std::abs(x) < 1 && std::abs(y) < 1 ? alpha : 0.0;
      EXPECT_NEAR(img.at(i, j)[3], expected, 1e-6) << "x=" << x << " y=" << y;
    }
}

TEST(ReferenceRendererTest, FlatBoundaryCellIsWalkedThrough) {
  // Tet A on the plane z = 0, and a flat cell B glued under its bottom face, with a fourth
  // vertex in that plane: rays from below enter through B's boundary faces, whose
  // orientation B itself cannot give.
  const std::array<glm::dvec3, 4> a{glm::dvec3(0.5, 0.5, 1.5), glm::dvec3(0, 0, 0), glm::dvec3(2, 0, 0),
                                    glm::dvec3(0, 2, 0)};
  std::vector<glm::dvec3> world(a.begin(), a.end());
  world.push_back({0.5, 0.5, 0});
  const TetMesh mesh = reference::test::meshFrom(world, {{0, 1, 2, 3}, {4, 1, 2, 3}},
                                                 [](const glm::dvec3&) { return 0.5; }, false);
  ASSERT_EQ(mesh.signedVolumes()[1], 0.0);
  for (double elevation : {-60.0, 50.0}) {
    Scene s = sceneFor(mesh, constantTf(0.8, 0.5), 32, 32);
    s.camera.azimuth(20);
    s.camera.elevation(elevation);
    s.camera.orthogonalizeViewUp();
    s.camera.resetClippingRange(mesh.bounds());
    FrameStats stats;
    const ImageRGBA img = renderReference(s, &stats);
    EXPECT_LE(maxChordError(s, img, reference::test::tetPlanes(a), 1.6), 1e-5) << elevation;
    for (const auto& [name, value] : stats.counters)
      if (name == counter::kSkippedBoundaryFaces) {
        EXPECT_EQ(value, 0);
      }
  }
}

// s = x across the box [0, 2]×[0, 1]×[0, 1] scaled to [0, 1]: closed forms along the chord.
struct SlabCase {
  TetMesh mesh = cubeGridMesh({4, 2, 2}, {0, 0, 0}, 0.5, [](int, int, int) { return true; },
                              [](const glm::dvec3& p) { return p.x / 2; });
  std::vector<HalfSpace> planes = boxPlanes({0, 0, 0}, {2, 1, 1});
  Scene scene(const TransferFunction& tf) const {
    Scene s = sceneFor(mesh, tf, 32, 24);
    s.camera.azimuth(50);
    s.camera.elevation(25);
    s.camera.orthogonalizeViewUp();
    s.camera.resetClippingRange(mesh.bounds());
    return s;
  }
};

TEST(ReferenceRendererTest, SlabWithLinearColourAndConstantOpacity) {
  const SlabCase slab;
  const glm::dvec3 c0(1, 0.2, 0), c1(0, 0.5, 1);
  const double tau = 1.3;
  const Scene s = slab.scene(TransferFunction({{0.0, c0, tau}, {1.0, c1, tau}}));
  const ImageRGBA img = renderReference(s);
  double worst = 0;
  for (int j = 0; j < s.height; ++j)
    for (int i = 0; i < s.width; ++i) {
      const Ray r = s.camera.pixelRay(i, j, s.width, s.height);
      const auto [t0, t1] = clipRay(r, slab.planes);
      glm::dvec4 e(0.0);
      if (t1 > t0) {
        const double L = t1 - t0;
        const glm::dvec3 ca = glm::mix(c0, c1, (r.origin.x + t0 * r.direction.x) / 2);
        const glm::dvec3 cb = glm::mix(c0, c1, (r.origin.x + t1 * r.direction.x) / 2);
        // ∫₀ᴸ (Ca + (Cb−Ca) t/L) τ e^{−τt} dt
        const double a = -std::expm1(-tau * L);
        const double m1 = (a - tau * L * std::exp(-tau * L)) / tau;  // ∫ t τ e^{−τt}
        e = glm::dvec4(ca * a + (cb - ca) * (m1 / L), a);
      }
      for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(img.at(i, j)[k] - e[k]));
    }
  EXPECT_LE(worst, 1e-5);
}

TEST(ReferenceRendererTest, SlabWithConstantColourAndLinearOpacity) {
  const SlabCase slab;
  const double o0 = 0.1, o1 = 2.5;
  const Scene s = slab.scene(TransferFunction({{0.0, kColour, o0}, {1.0, kColour, o1}}, 0.7));
  const ImageRGBA img = renderReference(s);
  double worst = 0;
  for (int j = 0; j < s.height; ++j)
    for (int i = 0; i < s.width; ++i) {
      const Ray r = s.camera.pixelRay(i, j, s.width, s.height);
      const auto [t0, t1] = clipRay(r, slab.planes);
      double alpha = 0;
      if (t1 > t0) {
        const double sa = (r.origin.x + t0 * r.direction.x) / 2, sb = (r.origin.x + t1 * r.direction.x) / 2;
        const double ta = (o0 + (o1 - o0) * sa) / 0.7, tb = (o0 + (o1 - o0) * sb) / 0.7;
        alpha = -std::expm1(-0.5 * (ta + tb) * (t1 - t0));
      }
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(img.at(i, j)[k] - kColour[k] * alpha));
      worst = std::max(worst, std::abs(img.at(i, j)[3] - alpha));
    }
  EXPECT_LE(worst, 1e-5);
}

double maxBruteError(const Scene& s, const ImageRGBA& img, double h) {
  const reference::test::BruteLocator loc(*s.mesh);
  double worst = 0;
  for (int j = 0; j < s.height; ++j)
    for (int i = 0; i < s.width; ++i) {
      const glm::dvec4 e =
          reference::test::bruteForceRay(*s.mesh, loc, s.tf, s.camera.pixelRay(i, j, s.width, s.height), h);
      for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(img.at(i, j)[k] - e[k]));
    }
  ::testing::Test::RecordProperty("max_abs_error_vs_brute_force", formatError(worst));
  return worst;
}

TEST(ReferenceRendererTest, SlabWithBreakpointsMatchesBruteForce) {
  const SlabCase slab;
  const Scene s = slab.scene(peakTf());
  EXPECT_LE(maxBruteError(s, renderReference(s), 2e-3), 1e-5);
}

TEST(ReferenceRendererTest, RingMeshReentersTheBoundary) {
  // A 3×3×1 ring of cubes (the middle one missing): rays see the mesh, the hole, the mesh.
  const TetMesh mesh = ringMesh();
  const Scene s = turnedSceneFor(mesh, peakTf(), 24, 24, 0, -70);
  FrameStats stats;
  const ImageRGBA img = renderReference(s, &stats);
  EXPECT_LE(maxBruteError(s, img, 2e-3), 1e-5);
  double reentries = 0;
  for (const auto& [name, value] : stats.counters)
    if (name == counter::kBoundaryReentries) reentries = value;
  EXPECT_GE(reentries, 20);
}

TEST(ReferenceRendererTest, CShapedMeshMatchesBruteForce) {
  const TetMesh mesh = cShapedMesh();
  const Scene s = turnedSceneFor(mesh, peakTf(), 24, 20, 75, -20);
  EXPECT_LE(maxBruteError(s, renderReference(s), 2e-3), 1e-5);
}

TEST(ReferenceRendererTest, CameraInsideTheMeshIntegratesFromTheNearPlane) {
  const TetMesh mesh = cubeGridMesh({3, 3, 3}, {0, 0, 0}, 1.0, [](int, int, int) { return true; },
                                    [](const glm::dvec3&) { return 0.5; });
  Scene s = sceneFor(mesh, constantTf(0.8, 1.0), 32, 24);
  eyeInsideTheCubes(s.camera);
  EXPECT_LE(maxChordError(s, renderReference(s), boxPlanes({0, 0, 0}, {3, 3, 3}), 0.8), 1e-5);
  // And the near plane cutting through the mesh from outside.
  Scene cut = sceneFor(mesh, constantTf(0.8, 1.0), 32, 24);
  cut.camera.azimuth(30);
  cut.camera.resetClippingRange(mesh.bounds());
  cut.camera.nearClip = cut.camera.distance() - 0.7;
  EXPECT_LE(maxChordError(cut, renderReference(cut), boxPlanes({0, 0, 0}, {3, 3, 3}), 0.8), 1e-5);
}

TEST(ReferenceRendererTest, CameraInsideTheRingMatchesBruteForce) {
  const TetMesh mesh = ringMesh([](const glm::dvec3& p) { return 0.5 + 0.3 * p.x * p.y; });
  Scene s = sceneFor(mesh, peakTf(), 24, 16);
  eyeInsideTheRing(s.camera);
  EXPECT_LE(maxBruteError(s, renderReference(s), 2e-3), 1e-5);
}

TEST(ReferenceRendererTest, ParallelProjectionMatchesChordLengths) {
  const TetMesh mesh = cubeGridMesh({2, 3, 2}, {-1, -1.5, -1}, 1.0, [](int, int, int) { return true; },
                                    [](const glm::dvec3&) { return 0.5; });
  Scene s = sceneFor(mesh, constantTf(0.5, 0.8), 40, 30);
  s.camera.parallel = true;
  s.camera.azimuth(30);
  s.camera.elevation(20);
  s.camera.orthogonalizeViewUp();
  s.camera.resetClippingRange(mesh.bounds());
  EXPECT_LE(maxChordError(s, renderReference(s), boxPlanes({-1, -1.5, -1}, {1, 1.5, 1}), 0.5 / 0.8), 1e-5);
}

// SPX (AVS UCD, ASCII): strongly non-convex, almost all cells inverted, one degenerate.
TetMesh readUcd(const std::string& path) {
  std::ifstream in(path);
  if (!in) return {};
  std::size_t nv = 0, nc = 0, nd = 0, ncd = 0, nm = 0;
  in >> nv >> nc >> nd >> ncd >> nm;
  std::vector<glm::dvec3> world(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    std::size_t id;
    in >> id >> world[i].x >> world[i].y >> world[i].z;
  }
  std::vector<Tet> tets(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    std::size_t id, mat;
    std::string type;
    in >> id >> mat >> type;
    for (auto& v : tets[c]) {
      in >> v;
      --v;
    }
  }
  std::string line;
  std::getline(in, line);
  std::getline(in, line);  // "1 1"
  std::getline(in, line);  // "density,"
  std::vector<double> s(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    std::size_t id;
    in >> id >> s[i];
  }
  std::size_t k = 0;
  TetMesh m = reference::test::meshFrom(world, std::move(tets), [&](const glm::dvec3&) { return s[k++]; },
                                        /*orient=*/false);
  m.sourcePath = path;
  return m;
}

TEST(ReferenceRendererTest, SpxMatchesBruteForce) {
  const TetMesh mesh = readUcd(std::string(PTVR_SHARED_MESHES) + "/spx/spx.inp");
  if (mesh.cellCount() == 0) GTEST_SKIP() << "spx.inp not found under " << PTVR_SHARED_MESHES;
  ASSERT_EQ(mesh.cellCount(), 12936u);
  const TransferFunction tf({{0.2, {0, 0, 1}, 0.05},
                             {0.3, {0, 1, 1}, 0.3},
                             {0.5, {1, 1, 0}, 0.05},
                             {0.7, {1, 0, 0}, 0.6},
                             {1.0, {1, 1, 1}, 0.2}});
  Scene s = sceneFor(mesh, tf, 20, 20);
  s.camera.azimuth(40);
  s.camera.elevation(25);
  s.camera.orthogonalizeViewUp();
  s.camera.resetClippingRange(mesh.bounds());
  FrameStats stats;
  const ImageRGBA img = renderReference(s, &stats);
  EXPECT_LE(maxBruteError(s, img, 5e-3), 2e-5);
  for (const auto& [name, value] : stats.counters)
    if (name == counter::kWalkStepLimits || name == counter::kSkippedEntries) {
      EXPECT_EQ(value, 0) << name;
    }
}

TEST(ReferenceRendererTest, FactoryMakesTheReference) {
  // registerBuiltinRenderers() adds this factory under "reference"; the test stays free of
  // the GL renderers that registration links.
  RendererRegistry registry;
  registry.add("reference", "exact", makeReferenceRenderer);
  EXPECT_EQ(registry.create("reference", {})->name(), "reference");
}

TEST(ReferenceRendererTest, BadSceneMessages) {
  ReferenceRenderer r;
  FrameStats stats;
  Scene s;
  EXPECT_THROW(r.render(s, stats), Error);
  TetMesh mesh = cubeGridMesh({1, 1, 1}, {0, 0, 0}, 1, [](int, int, int) { return true; },
                              [](const glm::dvec3&) { return 0.0; });
  s.mesh = &mesh;
  s.array = 3;
  try {
    r.render(s, stats);
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no point array 3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ptvr
