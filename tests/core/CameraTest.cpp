// Camera against hand-computed values for vtkCamera's conventions, and against numbers
// printed by VTK 9.1 itself (vtkRenderer::ResetCamera / ResetCameraClippingRange,
// vtkCamera::Azimuth / Elevation / OrthogonalizeViewUp, with the renderer's
// NearClippingPlaneTolerance set to 0.001) for the same sequences of calls.
#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <gtest/gtest.h>

#include "core/Camera.h"
#include "core/Error.h"

using namespace ptvr;

namespace {

Bounds box(glm::dvec3 lo, glm::dvec3 hi) {
  Bounds b;
  b.extend(lo);
  b.extend(hi);
  return b;
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tol, const char* what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

const double kDeg = std::numbers::pi / 180.0;

}  // namespace

TEST(CameraTest, ResetOnUnitCube) {
  const Camera c = Camera::reset(box({0, 0, 0}, {1, 1, 1}));
  const double radius = std::sqrt(3.0) / 2.0;
  const double d = radius / std::sin(15.0 * kDeg);
  EXPECT_NEAR(d, 3.3460652, 1e-7);
  expectNear(c.focalPoint, {0.5, 0.5, 0.5}, 1e-15, "focal point");
  expectNear(c.position, {0.5, 0.5, 0.5 + d}, 1e-12, "position");
  expectNear(c.viewUp, {0, 1, 0}, 0, "view-up");
  EXPECT_EQ(c.viewAngle, 30.0);
  EXPECT_FALSE(c.parallel);
  EXPECT_NEAR(c.parallelScale, radius, 1e-15);
  EXPECT_NEAR(c.distance(), d, 1e-12);
  expectNear(c.directionOfProjection(), {0, 0, -1}, 1e-15, "direction");
  // Corners at distances d - 0.5 and d + 0.5; near = 0.99(d - 0.5) - 0.5 * 1,
  // far = 1.01(d + 0.5) + 0.5 (far - near) with the new near.
  const double n = 0.99 * (d - 0.5) - 0.5;
  const double f = 1.01 * (d + 0.5) + 0.5 * (d + 0.5 - n);
  EXPECT_NEAR(c.nearClip, n, 1e-12);
  EXPECT_NEAR(c.farClip, f, 1e-12);
  // VTK 9.1 printed: pos 0.5 0.5 3.846065215, clip 2.317604563 4.648756193.
  EXPECT_NEAR(c.position.z, 3.846065215, 1e-9);
  EXPECT_NEAR(c.nearClip, 2.317604563, 1e-9);
  EXPECT_NEAR(c.farClip, 4.648756193, 1e-9);
}

TEST(CameraTest, ResetMatchesVtkOnOtherBoxes) {
  // VTK 9.1: bounds (-1,3, 2,2.5, 0,7) -> pos 1 2.25 19.1050093, parallel scale
  // 4.038873605, clip 8.483959205 24.60658444.
  const Camera c = Camera::reset(box({-1, 2, 0}, {3, 2.5, 7}));
  expectNear(c.position, {1, 2.25, 19.1050093}, 1e-7, "position");
  EXPECT_NEAR(c.parallelScale, 4.038873605, 1e-9);
  EXPECT_NEAR(c.nearClip, 8.483959205, 1e-8);
  EXPECT_NEAR(c.farClip, 24.60658444, 1e-7);
  // A point: radius 0.5 -> pos z 1.931851653, clip 1.809523156 2.090497769 (the
  // minimum gap rule widens the zero range first).
  const Camera p = Camera::reset(box({0, 0, 0}, {0, 0, 0}));
  EXPECT_NEAR(p.parallelScale, 0.5, 1e-15);
  EXPECT_NEAR(p.position.z, 1.931851653, 1e-9);
  EXPECT_NEAR(p.nearClip, 1.809523156, 1e-9);
  EXPECT_NEAR(p.farClip, 2.090497769, 1e-9);
}

TEST(CameraTest, ResetPortraitAspectNarrowsTheAngle) {
  const Bounds b = box({0, 0, 0}, {1, 1, 1});
  const double radius = std::sqrt(3.0) / 2.0;
  const Camera wide = Camera::reset(b, 2.0);
  EXPECT_NEAR(wide.distance(), radius / std::sin(15.0 * kDeg), 1e-12);
  const Camera tall = Camera::reset(b, 0.5);
  const double half = std::atan(std::tan(15.0 * kDeg) * 0.5);
  EXPECT_NEAR(tall.distance(), radius / std::sin(half), 1e-12);
  EXPECT_EQ(tall.viewAngle, 30.0);
}

TEST(CameraTest, ResetRejectsEmptyBounds) {
  try {
    Camera::reset(Bounds{});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("Camera::reset"), std::string::npos) << e.what();
  }
}

TEST(CameraTest, Azimuth90MovesTheEyeToPlusX) {
  Camera c = Camera::reset(box({0, 0, 0}, {1, 1, 1}));
  const double d = c.distance();
  c.azimuth(90);
  expectNear(c.position, {0.5 + d, 0.5, 0.5}, 1e-12, "position");
  expectNear(c.viewUp, {0, 1, 0}, 0, "view-up");
  expectNear(c.directionOfProjection(), {-1, 0, 0}, 1e-15, "direction");
  c.azimuth(-90);
  expectNear(c.position, {0.5, 0.5, 0.5 + d}, 1e-12, "back");
}

TEST(CameraTest, ElevationMovesTheEyeUp) {
  Camera c = Camera::reset(box({0, 0, 0}, {1, 1, 1}));
  const double d = c.distance();
  c.elevation(30);
  expectNear(c.position, {0.5, 0.5 + d * 0.5, 0.5 + d * std::cos(30 * kDeg)}, 1e-12, "pos");
  expectNear(c.viewUp, {0, 1, 0}, 0, "stored view-up unchanged, as in VTK");
  c.orthogonalizeViewUp();
  expectNear(c.viewUp, {0, std::cos(30 * kDeg), -0.5}, 1e-12, "orthogonalized");
}

TEST(CameraTest, Elevation90ThenOrthogonalize) {
  // VTK 9.1: position 0.5 3.846065215 0.5, view-up after OrthogonalizeViewUp (0, 2e-16, -1).
  Camera c = Camera::reset(box({0, 0, 0}, {1, 1, 1}));
  const double d = c.distance();
  c.elevation(90);
  expectNear(c.position, {0.5, 0.5 + d, 0.5}, 1e-12, "position");
  expectNear(c.viewUp, {0, 1, 0}, 0, "stored view-up");
  expectNear(c.transformUp(), {0, 0, -1}, 1e-15, "up used by the view matrix");
  const glm::dmat4 v = c.viewMatrix();
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) EXPECT_TRUE(std::isfinite(v[col][row]));
  c.orthogonalizeViewUp();
  expectNear(c.viewUp, {0, 0, -1}, 1e-15, "orthogonalized");
  EXPECT_FALSE(c.elevatedUp.has_value());
}

TEST(CameraTest, SequenceMatchesVtk) {
  // VTK's state after the previous test's calls followed by ResetCamera on
  // (-1,3, 2,2.5, 0,7): vtkRenderer::ResetCamera keeps the current direction (here the
  // eye above the focal point) and view-up (0, 0, -1). Then Azimuth(30), Elevation(40),
  // ... as printed by VTK.
  const Bounds b = box({-1, 2, 0}, {3, 2.5, 7});
  Camera c = Camera::reset(b);
  c.position = c.focalPoint + c.distance() * glm::dvec3(0, 1, 0);
  c.viewUp = {0, 1.990797465e-16, -1};
  c.azimuth(30);
  c.elevation(40);
  expectNear(c.position, {6.977065329, 12.60258083, -6.530706626}, 1e-8, "az30 el40");
  c.orthogonalizeViewUp();
  expectNear(c.viewUp, {-0.3213938048, -0.5566703992, -0.7660444431}, 1e-9, "ortho");
  c.resetClippingRange(b);
  EXPECT_NEAR(c.nearClip, 9.117466623, 1e-8);
  EXPECT_NEAR(c.farClip, 23.80912912, 1e-7);
  // Elevation past the pole, then Azimuth before orthogonalizing: VTK rotates about the
  // stored (unrotated) view-up and rebuilds the view transform from it.
  c.elevation(120);
  expectNear(c.position, {-6.331956042, -10.44932038, -1.837227517}, 1e-8, "el120");
  c.azimuth(20);
  expectNear(c.position, {-8.462812777, -8.802844996, -2.139690331}, 1e-8, "az20");
  c.orthogonalizeViewUp();
  expectNear(c.viewUp, {0.4075208009, 0.1134504668, -0.9061212879}, 1e-9, "ortho 2");
  c.resetClippingRange(b);
  EXPECT_NEAR(c.nearClip, 10.16596149, 1e-8);
  EXPECT_NEAR(c.farClip, 22.4892901, 1e-7);
}

TEST(CameraTest, ClippingRangeInsideAndFlat) {
  const Bounds b = box({-1, 2, 0}, {3, 2.5, 7});
  Camera c;
  c.position = {0.5, 2.2, 3};
  c.focalPoint = {0.5, 2.2, 0};
  c.resetClippingRange(b);
  // Inside the box: near falls back to far * tolerance. VTK: 0.00528 5.28.
  EXPECT_NEAR(c.nearClip, 0.00528, 1e-12);
  EXPECT_NEAR(c.farClip, 5.28, 1e-12);
  EXPECT_NEAR(c.nearClip, 0.001 * c.farClip, 1e-15);
  c.parallel = true;
  c.parallelScale = 2;
  c.resetClippingRange(b);
  EXPECT_NEAR(c.nearClip, 0.00528, 1e-12);
  // A flat box seen face-on: the minimum gap rule. VTK: parallel 4.256 4.818,
  // perspective 4.215051498 4.869545727.
  const Bounds flat = box({0, 0, 0.5}, {1, 1, 0.5});
  c.position = {0.5, 0.5, 5};
  c.focalPoint = {0.5, 0.5, 0};
  c.resetClippingRange(flat);
  EXPECT_NEAR(c.nearClip, 4.256, 1e-12);
  EXPECT_NEAR(c.farClip, 4.818, 1e-12);
  c.parallel = false;
  c.resetClippingRange(flat);
  EXPECT_NEAR(c.nearClip, 4.215051498, 1e-9);
  EXPECT_NEAR(c.farClip, 4.869545727, 1e-9);
  // A different tolerance.
  c.position = {0.5, 2.2, 3};
  c.focalPoint = {0.5, 2.2, 0};
  c.resetClippingRange(b, 0.01);
  EXPECT_NEAR(c.nearClip, 0.0528, 1e-12);
}

TEST(CameraTest, ZoomHalvesTheAngleOrTheScale) {
  Camera c = Camera::reset(box({0, 0, 0}, {1, 1, 1}));
  const double scale = c.parallelScale;
  c.zoom(2);
  EXPECT_DOUBLE_EQ(c.viewAngle, 15.0);
  EXPECT_DOUBLE_EQ(c.parallelScale, scale);
  c.parallel = true;
  c.zoom(2);
  EXPECT_DOUBLE_EQ(c.viewAngle, 15.0);
  EXPECT_DOUBLE_EQ(c.parallelScale, scale / 2);
  c.zoom(0);  // ignored, like VTK
  c.zoom(-1);
  EXPECT_DOUBLE_EQ(c.parallelScale, scale / 2);
}

TEST(CameraTest, ViewMatrixIsLookAt) {
  Camera c = Camera::reset(box({0, 0, 0}, {1, 1, 1}));
  const glm::dmat4 v = c.viewMatrix();
  // VTK's view transform for this camera: identity rotation, translation -position.
  EXPECT_DOUBLE_EQ(v[0][0], 1);
  EXPECT_DOUBLE_EQ(v[1][1], 1);
  EXPECT_DOUBLE_EQ(v[2][2], 1);
  EXPECT_DOUBLE_EQ(v[3][0], -0.5);
  EXPECT_DOUBLE_EQ(v[3][1], -0.5);
  EXPECT_NEAR(v[3][2], -c.position.z, 1e-15);
  // After azimuth 90 the eye looks along -x: world +x maps to eye +z, the focal point
  // to (0, 0, -distance).
  c.azimuth(90);
  const glm::dmat4 w = c.viewMatrix();
  const glm::dvec4 fp = w * glm::dvec4(c.focalPoint, 1.0);
  expectNear(glm::dvec3(fp), {0, 0, -c.distance()}, 1e-12, "focal point in eye space");
  const glm::dvec4 ex = w * glm::dvec4(1, 0, 0, 0);
  expectNear(glm::dvec3(ex), {0, 0, 1}, 1e-15, "x axis");
  const glm::dvec4 eye = w * glm::dvec4(c.position, 1.0);
  expectNear(glm::dvec3(eye), {0, 0, 0}, 1e-12, "eye");
}

TEST(CameraTest, ProjectionMatrixEntries) {
  Camera c;
  c.nearClip = 4.215051498;
  c.farClip = 4.869545727;
  const double aspect = 1.5;
  const glm::dmat4 p = c.projectionMatrix(aspect);
  const double f = 1.0 / std::tan(15.0 * kDeg);
  const double n = c.nearClip, fa = c.farClip;
  EXPECT_NEAR(p[0][0], f / aspect, 1e-14);
  EXPECT_NEAR(p[1][1], f, 1e-14);
  EXPECT_NEAR(p[2][2], (n + fa) / (n - fa), 1e-12);
  EXPECT_NEAR(p[3][2], 2 * n * fa / (n - fa), 1e-12);
  EXPECT_EQ(p[2][3], -1.0);
  EXPECT_EQ(p[3][3], 0.0);
  // VTK 9.1 GetProjectionTransformMatrix(1.5, -1, 1) for this range:
  // 2.48803 3.73205 -13.8803 -62.7214.
  EXPECT_NEAR(p[0][0], 2.48803, 1e-5);
  EXPECT_NEAR(p[1][1], 3.73205, 1e-5);
  EXPECT_NEAR(p[2][2], -13.8803, 1e-4);
  EXPECT_NEAR(p[3][2], -62.7214, 1e-4);
  // Near and far planes map to NDC z = -1 and +1.
  for (double z : {n, fa}) {
    const glm::dvec4 clip = p * glm::dvec4(0, 0, -z, 1);
    EXPECT_NEAR(clip.z / clip.w, z == n ? -1.0 : 1.0, 1e-12);
  }
  c.parallel = true;
  c.parallelScale = 2;
  const glm::dmat4 o = c.projectionMatrix(aspect);
  EXPECT_NEAR(o[0][0], 1.0 / (2 * aspect), 1e-15);
  EXPECT_NEAR(o[1][1], 0.5, 1e-15);
  EXPECT_NEAR(o[2][2], -2.0 / (fa - n), 1e-12);
  EXPECT_NEAR(o[3][2], -(fa + n) / (fa - n), 1e-12);
  EXPECT_EQ(o[2][3], 0.0);
  EXPECT_EQ(o[3][3], 1.0);
}

namespace {

// A point along pixelRay(i, j) must land on the pixel centre in NDC, and tNear / tFar
// on the near / far planes (NDC z = -1 / +1).
void checkRays(const Camera& c, int w, int h) {
  const glm::dmat4 pv = c.projectionMatrix(double(w) / h) * c.viewMatrix();
  const int is[] = {0, w / 3, w - 1};
  const int js[] = {0, h / 2, h - 1};
  for (int i : is)
    for (int j : js) {
      const Ray r = c.pixelRay(i, j, w, h);
      EXPECT_NEAR(glm::length(r.direction), 1.0, 1e-14);
      const double ex = 2.0 * (i + 0.5) / w - 1.0, ey = 1.0 - 2.0 * (j + 0.5) / h;
      for (double s : {0.0, 0.25, 1.0}) {
        const double t = r.tNear + s * (r.tFar - r.tNear);
        const glm::dvec4 clip = pv * glm::dvec4(r.origin + t * r.direction, 1.0);
        const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
        EXPECT_NEAR(ndc.x, ex, 1e-9) << "pixel " << i << "," << j << " s " << s;
        EXPECT_NEAR(ndc.y, ey, 1e-9) << "pixel " << i << "," << j << " s " << s;
        if (s == 0.0) {
          EXPECT_NEAR(ndc.z, -1.0, 1e-9) << "near plane";
        }
        if (s == 1.0) {
          EXPECT_NEAR(ndc.z, 1.0, 1e-9) << "far plane";
        }
      }
    }
}

}  // namespace

TEST(CameraTest, PixelRayMatchesMatricesPerspective) {
  Camera c = Camera::reset(box({-1, 2, 0}, {3, 2.5, 7}));
  c.azimuth(35);
  c.elevation(-20);
  c.orthogonalizeViewUp();
  c.resetClippingRange(box({-1, 2, 0}, {3, 2.5, 7}));
  checkRays(c, 64, 48);
  checkRays(c, 30, 71);
  // The central ray of an odd-sized image is the view direction, tNear = nearClip.
  const Ray r = c.pixelRay(7, 7, 15, 15);
  expectNear(r.direction, c.directionOfProjection(), 1e-14, "central ray");
  EXPECT_NEAR(r.tNear, c.nearClip, 1e-12);
  expectNear(r.origin, c.position, 0, "origin is the eye");
}

TEST(CameraTest, PixelRayMatchesMatricesParallel) {
  Camera c = Camera::reset(box({-1, 2, 0}, {3, 2.5, 7}));
  c.parallel = true;
  c.azimuth(-60);
  c.elevation(25);
  c.orthogonalizeViewUp();
  c.resetClippingRange(box({-1, 2, 0}, {3, 2.5, 7}));
  checkRays(c, 64, 48);
  checkRays(c, 30, 71);
  const Ray r = c.pixelRay(0, 0, 40, 20);
  expectNear(r.direction, c.directionOfProjection(), 1e-14, "parallel rays");
  EXPECT_EQ(r.tNear, c.nearClip);
  EXPECT_EQ(r.tFar, c.farClip);
}

TEST(CameraTest, PixelRayRightAfterElevationUsesTheTransformUp) {
  Camera c = Camera::reset(box({0, 0, 0}, {1, 1, 1}));
  c.elevation(90);
  checkRays(c, 20, 10);
}
