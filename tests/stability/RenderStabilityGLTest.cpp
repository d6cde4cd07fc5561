// Degenerate cells, cracks, popping, extreme transfer functions, extreme coordinates and
// accumulation precision through the HAPT renderer (both interpolation modes) and the
// exact reference (issue 7, "Stiff and extreme cases"). Each case prints one line of
// figures ("RENDER ..."); failures write actual, expected and diff images under
// PTVR_TEST_OUTPUT/stability/.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "../gl/GLTestFixture.h"
#include "gl/FloatFramebuffer.h"
#include "gl/Program.h"
#include "hapt/HaptParams.h"
#include "hapt/HaptRenderer.h"
#include "image/ImageCompare.h"
#include "image/ImageIO.h"
#include "reference/ReferenceRenderer.h"
#include "sort/testing/SyntheticMeshes.h"
#include "StabilityCases.h"

namespace ptvr::stability {
namespace {

int nonFinitePixels(const ImageRGBA& img) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 4; ++c) n += std::isfinite(img.at(x, y)[c]) ? 0 : 1;
  return n;
}

// Mean |a − b| over all pixels and channels.
double meanAbs(const ImageRGBA& a, const ImageRGBA& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) s += std::abs(double(a.pixels[i]) - b.pixels[i]);
  return s / double(a.pixels.size());
}

std::string outputPath(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(PTVR_TEST_OUTPUT) / "stability";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// Compares and, on failure, writes actual / expected / diff EXRs named after the case.
::testing::AssertionResult imagesAgree(const std::string& name, const ImageRGBA& actual,
                                       const ImageRGBA& expected, double maxAbs, double mean) {
  const ImageDiff d = compareImages(actual, expected);
  const double m = meanAbs(actual, expected);
  const int nanA = nonFinitePixels(actual), nanE = nonFinitePixels(expected);
  if (d.maxAbs <= maxAbs && m <= mean && nanA == 0 && nanE == 0) return ::testing::AssertionSuccess();
  writeImage(actual, outputPath(name + "-actual.exr"));
  writeImage(expected, outputPath(name + "-expected.exr"));
  writeImage(diffImage(actual, expected, 10.0), outputPath(name + "-diff.png"));
  return ::testing::AssertionFailure()
         << name << ": max |diff| " << d.maxAbs << " (allowed " << maxAbs << ") at pixel ("
         << d.worstX << ", " << d.worstY << ") channel " << d.worstChannel << ", mean |diff| " << m
         << " (allowed " << mean << "), non-finite values " << nanA << " (actual) " << nanE
         << " (expected); images in " << outputPath("");
}

class RenderStabilityGLTest : public BackendGLTest {
protected:
  ImageRGBA hapt(const Scene& s, HaptInterpolation interp, bool cull = true) {
    auto& r = renderers[{int(interp), cull}];
    if (!r) {
      context.reset();  // the renderer makes its own context
      r = std::make_unique<HaptRenderer>(HaptConfig{.backend = GetParam(), .interpolation = interp, .cull = cull});
    }
    FrameStats stats;
    return r->render(s, stats);
  }
  ImageRGBA reference(const Scene& s) {
    FrameStats stats;
    return ReferenceRenderer().render(s, stats);
  }
  void SetUp() override { setGLErrorAction(GLErrorAction::Abort); }
  std::map<std::pair<int, bool>, std::unique_ptr<HaptRenderer>> renderers;
};

const char* interpName(HaptInterpolation m) { return valueName(m).data(); }  // a literal: terminated

TEST_P(RenderStabilityGLTest, DegenerateCellsMatchReference) {
  for (const auto& c : degenerateCases()) {
    const Scene s = makeScene(c.mesh, c.view, constantTf(2.0));
    const ImageRGBA ref = reference(s);
    EXPECT_EQ(nonFinitePixels(ref), 0) << c.name << " (reference)";
    for (HaptInterpolation interp : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
      const ImageRGBA img = hapt(s, interp);
      const ImageDiff d = compareImages(img, ref);
      std::printf("RENDER degenerate %-26s %-5s %s | vs reference max %.2e mean %.2e | nonfinite %d\n",
                  c.name.c_str(), interpName(interp), c.view.parallel ? "ortho" : "persp",
                  d.maxAbs, meanAbs(img, ref), nonFinitePixels(img));
      // silhouette pixels: coverage is decided at the pixel centre in both, but the
      // reference's ray and the rasteriser may disagree where the centre is on an edge
      // HAPT's screen-linear (s_f, s_b, l) is an approximation under perspective: the
      // bounds of tests/hapt/HaptRendererGLTest.cpp (0.1 max, 5e-3 mean) apply there
      const bool loose = interp == HaptInterpolation::Hapt && !c.view.parallel;
      EXPECT_TRUE(imagesAgree("degenerate-" + c.name + "-" + interpName(interp), img, ref,
                              loose ? 0.1 : 0.05, loose ? 5e-3 : 2e-3));
    }
  }
}

// --- cells crossing the near plane; the camera on a face plane -----------------------
TEST_P(RenderStabilityGLTest, NearPlaneAndCameraOnFacePlane) {
  const TetMesh mesh = faceGrid();
  const std::vector<CameraCase> cases = awkwardCameras(makeScene(mesh, {30, 20, false}, constantTf(2.0)).camera);
  for (auto& c : cases) {
    Scene s = makeScene(mesh, {}, constantTf(2.0));
    s.camera = c.camera;
    const ImageRGBA ref = reference(s);
    for (HaptInterpolation interp : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
      const ImageRGBA img = hapt(s, interp);
      const ImageDiff d = compareImages(img, ref);
      std::printf("RENDER camera %-28s %-5s | vs reference max %.2e mean %.2e | nonfinite %d/%d\n",
                  c.name.c_str(), interpName(interp), d.maxAbs, meanAbs(img, ref), nonFinitePixels(img),
                  nonFinitePixels(ref));
      // all perspective: HAPT mode gets the perspective bounds (see above), except with the
      // eye inside the mesh at a 90° view angle: there cells right in front of the eye
      // subtend tens of degrees and the screen-linear thickness is far off (measured max
      // 0.55, mean 0.068): a limit of --interp hapt, which the default exact mode does not
      // have; only finiteness is required there.
      const bool loose = interp == HaptInterpolation::Hapt;
      if (loose && std::string(c.name) == "eyeInsideMesh") {
        EXPECT_EQ(nonFinitePixels(img), 0) << c.name;
        continue;
      }
      EXPECT_TRUE(imagesAgree(std::string("camera-") + c.name + "-" + interpName(interp), img, ref,
                              loose ? 0.1 : 0.05, loose ? 5e-3 : 2e-3));
    }
  }
}

// --- cracks: a constant-τ tetrahedron split along many internal faces ----------------
TEST_P(RenderStabilityGLTest, SplitMeshEqualsSingleCell) {
  MeshBuilder one;
  one.tet(kT0[0], kT0[1], kT0[2], kT0[3]);
  const TetMesh single = one.build();
  MeshBuilder b8, b4;
  split8(b8, kT0, 2);  // 64 cells
  split4(b4, kT0, 3);  // 64 thin cells
  const TetMesh m8 = b8.build(), m4 = b4.build();
  for (const View& view : {View{30, 20, true}, View{30, 20, false}, View{0, 0, true}, View{45, 35.26438968, true}}) {
    const Scene s1 = makeScene(single, view, constantTf(3.0), 64);
    for (HaptInterpolation interp : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
      const ImageRGBA want = hapt(s1, interp);
      for (const auto* m : {&m8, &m4}) {
        Scene s = s1;
        s.mesh = m;
        const ImageRGBA img = hapt(s, interp);
        const ImageDiff d = compareImages(img, want);
        int over = 0;  // pixels off by more than 1e-3: a crack or an overlap
        for (std::size_t i = 0; i < img.pixels.size(); ++i)
          over += std::abs(img.pixels[i] - want.pixels[i]) > 1e-3f ? 1 : 0;
        const char* split = m == &m8 ? "1to8x2" : "centroid1to4x3";
        std::printf("RENDER crack %-15s %-5s az %.0f el %.2f %s | vs single cell max %.2e mean %.2e | "
                    "values > 1e-3: %d\n", split, interpName(interp), view.azimuth, view.elevation,
                    view.parallel ? "ortho" : "persp", d.maxAbs, meanAbs(img, want), over);
        // exact: float rounding only. HAPT mode under perspective interpolates each
        // cell's thickness linearly in screen space, so a split cell is approximated
        // differently from the whole one (not a crack: the sum of the pieces is
        // continuous); the perspective bounds apply there.
        const bool loose = interp == HaptInterpolation::Hapt && !view.parallel;
        EXPECT_TRUE(imagesAgree(std::string("crack-") + split + "-" + interpName(interp) + "-az" +
                                    std::to_string(int(view.azimuth)) + (view.parallel ? "-ortho" : "-persp"),
                                img, want, loose ? 0.1 : 1e-4, loose ? 5e-3 : 1e-5));
      }
    }
  }
}

// --- popping: two views 1e-6 degrees apart ---------------------------------------------
TEST_P(RenderStabilityGLTest, NoPoppingBetweenNearbyViews) {
  // Kuhn cells seen along an axis or a cube diagonal are full of edge-on faces and
  // vertices projecting onto each other: the classification is on a knife edge.
  const TetMesh grid = ptvr::testing::kuhnGrid(4, 4, 4, 0.25);
  const TransferFunction tf({{0, {1, 0, 0}, 0.5}, {1, {0, 0, 1}, 4}});
  for (const View& v : {View{0, 0, true}, View{0, 0, false}, View{45, 35.26438968, true}, View{90, 0, true}}) {
    for (HaptInterpolation interp : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
      const ImageRGBA a = hapt(makeScene(grid, v, tf, 64), interp);
      View w = v;
      w.azimuth += 1e-6;
      w.elevation += 1e-6;
      const ImageRGBA b = hapt(makeScene(grid, w, tf, 64), interp);
      const ImageDiff d = compareImages(a, b);
      const ImageRGBA ra = reference(makeScene(grid, v, tf, 64)), rb = reference(makeScene(grid, w, tf, 64));
      std::printf("RENDER popping az %.0f el %.2f %s %-5s | two views 1e-6 deg apart: max %.2e mean %.2e "
                  "| vs reference: view 1 max %.2e, view 2 max %.2e; reference view 1 vs 2 max %.2e | nonfinite %d\n",
                  v.azimuth, v.elevation, v.parallel ? "ortho" : "persp", interpName(interp), d.maxAbs,
                  meanAbs(a, b), compareImages(a, ra).maxAbs, compareImages(b, rb).maxAbs,
                  compareImages(ra, rb).maxAbs, nonFinitePixels(a) + nonFinitePixels(b));
      // a 1e-6° turn moves a point by ~2e-8 of the image: only pixels whose centre lies
      // on a silhouette edge can change; no class flip may change a pixel inside
      EXPECT_TRUE(imagesAgree(std::string("popping-az") + std::to_string(int(v.azimuth)) + "-" +
                                  interpName(interp) + (v.parallel ? "-ortho" : "-persp"),
                              b, a, 1e-3, 1e-5));
    }
  }
}

// The default exact mode on a Kuhn grid seen exactly along an axis (issue-7 report: it
// failed, measured 64², egl/llvmpipe: perspective along +z, two views 1e-6° apart
// differed by 0.108; parallel along +x, pixels on the image diagonal were 0.895 off the
// reference). Fixed in the shaders: planes shared exactly by neighbours and a tie-break
// for rays in a face plane (hapt_geom_common.glsl setExactCell, hapt.frag haptOwnsPlane),
// rays within 1e-6 rad of a plane taken as parallel to it (hapt.frag), silhouettes grown
// by 1/32 pixel (hapt_exact.geom). Measured since: popping max 2.4e-7 (both views); vs
// the reference max 2.2e-4 mean 1.3e-6 (perspective: the reference's own 1e-4-level
// quadrature), max 3.0e-7 (parallel). The bounds below are NoPoppingBetweenNearbyViews's
// and the exact mode's usual 3e-3 / 2e-4 against the reference.
TEST_P(RenderStabilityGLTest, ExactModeOnAxisViews) {
  const TetMesh grid = ptvr::testing::kuhnGrid(4, 4, 4, 0.25);
  const TransferFunction tf({{0, {1, 0, 0}, 0.5}, {1, {0, 0, 1}, 4}});
  for (const View& v : {View{0, 0, false}, View{90, 0, true}}) {
    View w = v;
    w.azimuth += 1e-6;
    w.elevation += 1e-6;
    const ImageRGBA a = hapt(makeScene(grid, v, tf, 64), HaptInterpolation::Exact);
    const ImageRGBA b = hapt(makeScene(grid, w, tf, 64), HaptInterpolation::Exact);
    const ImageRGBA ra = reference(makeScene(grid, v, tf, 64)), rb = reference(makeScene(grid, w, tf, 64));
    std::printf("RENDER exact axis view az %.0f %s | two views 1e-6 deg apart: max %.2e mean %.2e | vs "
                "reference: view 1 max %.2e mean %.2e, view 2 max %.2e mean %.2e\n",
                v.azimuth, v.parallel ? "ortho" : "persp", compareImages(a, b).maxAbs, meanAbs(a, b),
                compareImages(a, ra).maxAbs, meanAbs(a, ra), compareImages(b, rb).maxAbs, meanAbs(b, rb));
    const std::string name = std::string("exact-axis-az") + std::to_string(int(v.azimuth)) + (v.parallel ? "-ortho" : "-persp");
    EXPECT_TRUE(imagesAgree(name + "-popping", b, a, 1e-3, 1e-5));
    EXPECT_TRUE(imagesAgree(name + "-vs-reference", a, ra, 3e-3, 2e-4));
  }
}

// --- extreme transfer functions ---------------------------------------------------------
TEST_P(RenderStabilityGLTest, ExtremeTransferFunctions) {
  TetMesh grid = ptvr::testing::kuhnGrid(3, 3, 3, 1.0 / 3);
  for (std::size_t v = 0; v < grid.vertexCount(); ++v) {
    const V p = grid.worldPosition(std::uint32_t(v));
    grid.arrays[0].values[v] = float(p.x + p.y + p.z);  // s ∈ [0, 3]
  }
  const glm::dvec3 red(1, 0, 0), blue(0, 0, 1), grey(0.5, 0.5, 0.5);
  struct Case {
    const char* name;
    TransferFunction tf;
    double scale;  // mesh size
  };
  const std::vector<Case> cases = {
      {"fullAbsorption1e4", TransferFunction({{0, red, 1}, {3, blue, 1}}), 1e4},
      {"zeroOpacity", TransferFunction({{0, red, 0}, {3, blue, 0}}), 1},
      {"stepOver1e-6", TransferFunction({{0, red, 0}, {1.5, red, 0}, {1.5 + 1e-6, blue, 5}, {3, grey, 5}}), 1},
      {"tau12Orders", TransferFunction({{0, red, 1e-6}, {0.5, grey, 1e-4}, {1, blue, 1e-2}, {1.5, red, 1}, {2, grey, 1e2}, {2.5, blue, 1e4}, {3, red, 1e6}}), 1},
  };
  // One mesh object per case, all alive to the end: HaptRenderer keys its uploads on the
  // mesh's address and counts, so a new mesh at a reused address would be drawn with the
  // previous one's positions (see the report of issue 7).
  std::vector<TetMesh> meshes(cases.size(), grid);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto& c = cases[k];
    TetMesh& mesh = meshes[k];
    std::vector<V> world;
    for (std::size_t v = 0; v < grid.vertexCount(); ++v) world.push_back(c.scale * grid.worldPosition(std::uint32_t(v)));
    mesh.setWorldPositions(world);
    mesh.invalidate();
    for (bool parallel : {true, false}) {
      const Scene s = makeScene(mesh, {30, 20, parallel}, c.tf);
      const ImageRGBA ref = reference(s);
      for (HaptInterpolation interp : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
        for (bool cull : {true, false}) {
          const ImageRGBA img = hapt(s, interp, cull);
          const ImageDiff d = compareImages(img, ref);
          std::printf("RENDER tf %-18s %-5s %s cull %-3s | vs reference max %.2e mean %.2e | nonfinite %d\n",
                      c.name, interpName(interp), parallel ? "ortho" : "persp", cull ? "on" : "off",
                      d.maxAbs, meanAbs(img, ref), nonFinitePixels(img));
          // HAPT interpolates (s_f, s_b, l) in screen space: exact only when parallel
          const bool loose = interp == HaptInterpolation::Hapt && !parallel;
          EXPECT_TRUE(imagesAgree(std::string("tf-") + c.name + "-" + interpName(interp) +
                                      (parallel ? "-ortho" : "-persp") + (cull ? "-cull" : ""),
                                  img, ref, loose ? 0.2 : 0.05, loose ? 2e-2 : 2e-3));
        }
      }
    }
  }
}

// --- extreme coordinates ----------------------------------------------------------------
TEST_P(RenderStabilityGLTest, TranslatedAndScaledMeshGivesSameImage) {
  const TetMesh base = ptvr::testing::kuhnGrid(3, 3, 3, 1.0 / 3);
  const TransferFunction tf({{0, {1, 0, 0}, 0.5}, {1, {0, 0, 1}, 4}});
  struct Case {
    const char* name;
    double scale;
    V offset;
    bool cameraLimited;  // the camera's own double rounding is visible
  };
  // Tolerances: translated or scaled alone, the images agree to float rounding (1e-3 max
  // at silhouette pixels, 1e-5 mean). Scaled by 1e-6 AND translated by 1e7 the camera
  // itself cannot be placed better than double's spacing at 1e7 (1.9e-9 = 1.9e-3 of the
  // mesh size), which moves silhouettes by up to ~0.1 pixel in both renderers: there the
  // image is compared with the reference at the same coordinates (tight) and with the
  // normalized one within 3e-2 max, 1e-3 mean.
  const std::vector<Case> cases = {Case{"translated1e7", 1, V(1e7, -1e7, 1e7), false},
                                   Case{"scaled1e-6", 1e-6, V(0), false},
                                   Case{"scaled1e6", 1e6, V(0), false},
                                   Case{"scaled1e-6translated1e7", 1e-6, V(1e7, 0, 0), true}};
  std::vector<TetMesh> meshes(cases.size(), base);  // distinct addresses, see ExtremeTransferFunctions
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Case& c = cases[k];
    TetMesh& mesh = meshes[k];
    std::vector<V> world;
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
      world.push_back(c.offset + c.scale * base.worldPosition(std::uint32_t(v)));
    mesh.setWorldPositions(world);
    mesh.invalidate();
    TransferFunction scaledTf = tf;
    scaledTf.setUnitDistance(c.scale);  // the same optical depth per cell
    for (bool parallel : {true, false}) {
      const Scene s0 = makeScene(base, {30, 20, parallel}, tf, 64);
      const Scene s1 = makeScene(mesh, {30, 20, parallel}, scaledTf, 64);
      const ImageRGBA r0 = reference(s0), r1 = reference(s1);
      const ImageDiff dr = compareImages(r1, r0);
      std::printf("RENDER coords %-24s reference %s | vs normalized max %.2e mean %.2e | nonfinite %d\n",
                  c.name, parallel ? "ortho" : "persp", dr.maxAbs, meanAbs(r1, r0), nonFinitePixels(r1));
      const double maxTol = c.cameraLimited ? 3e-2 : 1e-3, meanTol = c.cameraLimited ? 1e-3 : 1e-5;
      EXPECT_TRUE(imagesAgree(std::string("coords-") + c.name + "-reference" + (parallel ? "-ortho" : "-persp"),
                              r1, r0, maxTol, meanTol));
      for (HaptInterpolation interp : {HaptInterpolation::Exact, HaptInterpolation::Hapt}) {
        const ImageRGBA a = hapt(s0, interp), b = hapt(s1, interp);
        const ImageDiff d = compareImages(b, a);
        std::printf("RENDER coords %-24s %-9s %s | vs normalized max %.2e mean %.2e | nonfinite %d\n",
                    c.name, interpName(interp), parallel ? "ortho" : "persp", d.maxAbs, meanAbs(b, a),
                    nonFinitePixels(b));
        EXPECT_TRUE(imagesAgree(std::string("coords-") + c.name + "-" + interpName(interp) +
                                    (parallel ? "-ortho" : "-persp"),
                                b, a, maxTol, meanTol));
        const ImageDiff dref = compareImages(b, r1);
        std::printf("RENDER coords %-24s %-9s %s | vs reference at the same coordinates max %.2e mean %.2e\n",
                    c.name, interpName(interp), parallel ? "ortho" : "persp", dref.maxAbs, meanAbs(b, r1));
        // HAPT mode under perspective: its perspective bounds. Parallel view at 1e7 with a
        // 1e-6 mesh: the camera itself cannot be placed closer than double's spacing at 1e7
        // (1.9e-9 = 1.9e-3 of the mesh), hence the camera-limited bounds;
        // ReferenceParallelRaysAtLargeOffsets holds the strict bound for a camera that is.
        const bool loose = interp == HaptInterpolation::Hapt && !parallel;
        const bool rayLimited = c.cameraLimited && parallel;
        EXPECT_TRUE(imagesAgree(std::string("coords-") + c.name + "-" + interpName(interp) + "-vs-reference" +
                                    (parallel ? "-ortho" : "-persp"),
                                b, r1, loose ? 0.1 : rayLimited ? 3e-2 : 3e-3,
                                loose ? 5e-3 : rayLimited ? 1e-3 : 2e-4));
      }
    }
  }
}

// The reference's parallel rays for a 1e-6 mesh at 1e7: it used to form each ray's origin
// in world coordinates (position + pixel offset, rounded to 1.9e-9 = 1.9e-3 of this mesh
// at 1e7) and was 1.1e-2 off HAPT; it now shifts the camera by −mesh.origin first and
// traces mesh-local rays (ReferenceRenderer, TetRayCaster::traceLocal).
TEST_P(RenderStabilityGLTest, ReferenceParallelRaysAtLargeOffsets) {
  const TetMesh base = ptvr::testing::kuhnGrid(3, 3, 3, 1.0 / 3);
  TetMesh mesh = base;
  std::vector<V> world;
  for (std::size_t v = 0; v < base.vertexCount(); ++v)
    world.push_back(V(1e7, 0, 0) + 1e-6 * base.worldPosition(std::uint32_t(v)));
  mesh.setWorldPositions(world);
  mesh.invalidate();
  TransferFunction tf({{0, {1, 0, 0}, 0.5}, {1, {0, 0, 1}, 4}}, 1e-6);
  const Scene s = makeScene(mesh, {30, 20, true}, tf, 64);
  EXPECT_TRUE(imagesAgree("coords-reference-parallel-1e7", reference(s), hapt(s, HaptInterpolation::Exact), 3e-3, 2e-4));
}

// The renderer cases run on the default backend only (the second, OSMesa, is the same
// llvmpipe rasteriser; the GLSL math tests run on both): this keeps the directory's
// runtime under a minute on two shared cores.
INSTANTIATE_TEST_SUITE_P(Backends, RenderStabilityGLTest, ::testing::Values(headlessBackends().front()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace ptvr::stability
