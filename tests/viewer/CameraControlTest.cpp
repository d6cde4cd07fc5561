// Viewer camera moves against closed forms: a full turn of azimuth is the identity, an
// orbit keeps the distance and the focal point, and a pan by (dx, dy) of the view moves
// the old focal point to NDC (2dx, 2dy) in the new view.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "viewer/CameraControl.h"

using namespace ptvr;

namespace {

Camera startCamera(bool parallel) {
  Bounds b;
  b.extend({-1, -2, -3});
  b.extend({2, 1, 0.5});
  Camera c = Camera::reset(b, 4.0 / 3.0);
  c.parallel = parallel;
  return c;
}

glm::dvec3 ndc(const Camera& c, double aspect, const glm::dvec3& p) {
  const glm::dvec4 clip = c.projectionMatrix(aspect) * c.viewMatrix() * glm::dvec4(p, 1.0);
  return glm::dvec3(clip) / clip.w;
}

}  // namespace

TEST(CameraControlTest, FullAzimuthTurnIsIdentity) {
  Camera c = startCamera(false);
  const Camera before = c;
  for (int k = 0; k < 8; ++k) viewer::orbit(c, 45.0, 0.0);
  EXPECT_NEAR(glm::length(c.position - before.position), 0.0, 1e-9 * before.distance());
  EXPECT_NEAR(glm::length(c.viewUp - before.viewUp), 0.0, 1e-12);
}

TEST(CameraControlTest, OrbitKeepsDistanceFocalPointAndOrthogonalUp) {
  Camera c = startCamera(false);
  const double d = c.distance();
  const glm::dvec3 fp = c.focalPoint;
  viewer::orbit(c, 37.0, 23.0);
  viewer::orbit(c, -11.0, 71.0);
  EXPECT_NEAR(c.distance(), d, 1e-9 * d);
  EXPECT_EQ(c.focalPoint, fp);
  EXPECT_NEAR(glm::dot(c.viewUp, c.directionOfProjection()), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(c.viewUp), 1.0, 1e-12);
  EXPECT_FALSE(c.elevatedUp.has_value());  // viewUp is the up the view uses (transformUp())
}

TEST(CameraControlTest, ElevationAnglesAddUp) {
  Camera a = startCamera(false), b = startCamera(false);
  viewer::orbit(a, 0.0, 20.0);
  viewer::orbit(a, 0.0, 30.0);
  viewer::orbit(b, 0.0, 50.0);
  EXPECT_NEAR(glm::length(a.position - b.position), 0.0, 1e-9 * a.distance());
}

class PanTest : public ::testing::TestWithParam<bool> {};

TEST_P(PanTest, OldFocalPointLandsAtTwiceTheFraction) {
  const double aspect = 4.0 / 3.0;
  Camera c = startCamera(GetParam());
  const glm::dvec3 fp = c.focalPoint;
  const glm::dvec3 dir = c.directionOfProjection();
  viewer::pan(c, 0.1, -0.25, aspect);
  const glm::dvec3 p = ndc(c, aspect, fp);
  EXPECT_NEAR(p.x, 0.2, 1e-9);
  EXPECT_NEAR(p.y, -0.5, 1e-9);
  EXPECT_NEAR(glm::length(c.directionOfProjection() - dir), 0.0, 1e-12);  // a translation
}

INSTANTIATE_TEST_SUITE_P(PerspectiveAndParallel, PanTest, ::testing::Values(false, true));

TEST(CameraControlTest, ZoomDividesTheViewAngleAndClampsIt) {
  Camera c = startCamera(false);
  EXPECT_DOUBLE_EQ(viewer::zoom(c, 2.0), 2.0);
  EXPECT_DOUBLE_EQ(c.viewAngle, 15.0);
  viewer::zoom(c, 1e9);
  EXPECT_DOUBLE_EQ(c.viewAngle, viewer::kMinViewAngle);
  viewer::zoom(c, 1e-9);
  EXPECT_DOUBLE_EQ(c.viewAngle, viewer::kMaxViewAngle);
  EXPECT_DOUBLE_EQ(viewer::zoom(c, -1.0), 1.0);  // ignored, as vtkCamera::Zoom does
  EXPECT_DOUBLE_EQ(c.viewAngle, viewer::kMaxViewAngle);
}

TEST(CameraControlTest, ParallelZoomDividesTheScale) {
  Camera c = startCamera(true);
  const double s = c.parallelScale;
  viewer::zoom(c, 4.0);
  EXPECT_DOUBLE_EQ(c.parallelScale, s / 4.0);
  EXPECT_DOUBLE_EQ(viewer::viewHeightAtFocalPlane(c), s / 2.0);
}
