#include "core/Camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "core/Error.h"

namespace ptvr {

namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// Right-handed rotation of v by `degrees` about `axis` (Rodrigues), like
// vtkTransform::RotateWXYZ; a zero axis or angle leaves v alone, as VTK does.
glm::dvec3 rotate(const glm::dvec3& v, double degrees, const glm::dvec3& axis) {
  const double len = glm::length(axis);
  if (degrees == 0.0 || len == 0.0) return v;
  const glm::dvec3 k = axis / len;
  const double c = std::cos(radians(degrees)), s = std::sin(radians(degrees));
  return v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1.0 - c);
}

// The rows of the view rotation: sideways (x), orthogonal view-up (y) and view-plane
// normal (z, from the focal point to the eye), as vtkPerspectiveTransform::SetupCamera
// builds them.
struct Basis {
  glm::dvec3 right, up, normal;
};

Basis viewBasis(const glm::dvec3& position, const glm::dvec3& focalPoint, const glm::dvec3& up) {
  Basis b;
  glm::dvec3 n = position - focalPoint;
  const double nl = glm::length(n);
  b.normal = nl > 0 ? n / nl : glm::dvec3(0, 0, 1);
  glm::dvec3 r = glm::cross(up, b.normal);
  double rl = glm::length(r);
  if (!(rl > 1e-300)) {
    // View-up parallel to the view direction. VTK would build a degenerate matrix
    // (zero rows); we pick the coordinate axis least aligned with the view instead so
    // that the matrix stays invertible.
    const glm::dvec3 a = glm::abs(b.normal);
    const glm::dvec3 helper = (a.x <= a.y && a.x <= a.z)   ? glm::dvec3(1, 0, 0)
                              : (a.y <= a.z)               ? glm::dvec3(0, 1, 0)
                                                           : glm::dvec3(0, 0, 1);
    r = glm::cross(helper, b.normal);
    rl = glm::length(r);
  }
  b.right = r / rl;
  b.up = glm::cross(b.normal, b.right);
  return b;
}

}  // namespace

Camera Camera::reset(const Bounds& bounds) { return reset(bounds, 1.0); }

Camera Camera::reset(const Bounds& bounds, double aspect) {
  if (bounds.empty()) throw Error("Camera::reset: the bounds are empty (nothing to look at)");
  if (!(aspect > 0) || !std::isfinite(aspect))
    throw Error("Camera::reset: aspect " + std::to_string(aspect) + " is not a positive number");
  Camera cam;
  const glm::dvec3 e = bounds.extent();
  const double sq = glm::dot(e, e);
  // vtkRenderer::ResetCamera: a zero-size box counts as a diagonal of 1.
  const double radius = 0.5 * std::sqrt(sq == 0.0 ? 1.0 : sq);
  double angle = radians(cam.viewAngle);
  if (aspect < 1.0) angle = 2.0 * std::atan(std::tan(0.5 * angle) * aspect);
  // The eye sits where the view cone is tangent to the bounding sphere.
  const double dist = radius / std::sin(0.5 * angle);
  cam.focalPoint = bounds.center();
  cam.position = cam.focalPoint + dist * glm::dvec3(0, 0, 1);
  cam.viewUp = {0, 1, 0};
  cam.parallelScale = radius;
  cam.resetClippingRange(bounds);
  return cam;
}

glm::dvec3 Camera::transformUp() const {
  if (elevatedUp && elevatedUp->position == position && elevatedUp->focalPoint == focalPoint &&
      elevatedUp->viewUp == viewUp)
    return elevatedUp->up;
  return viewUp;
}

void Camera::azimuth(double degrees) {
  position = focalPoint + rotate(position - focalPoint, degrees, viewUp);
}

void Camera::elevation(double degrees) {
  // vtkCamera::Elevation rotates about minus the first row of the current view
  // transform, i.e. about -(direction × view-up): positive angles move the eye up.
  const Basis b = viewBasis(position, focalPoint, transformUp());
  const glm::dvec3 axis = -b.right;
  const glm::dvec3 rotatedUp = rotate(viewUp, degrees, axis);
  position = focalPoint + rotate(position - focalPoint, degrees, axis);
  elevatedUp = ElevatedUp{position, focalPoint, viewUp, rotatedUp};
}

void Camera::zoom(double factor) {
  if (!(factor > 0) || !std::isfinite(factor)) return;  // vtkCamera::Zoom ignores these
  if (parallel)
    parallelScale /= factor;
  else
    viewAngle /= factor;
}

void Camera::orthogonalizeViewUp() {
  viewUp = viewBasis(position, focalPoint, transformUp()).up;
  elevatedUp.reset();
}

glm::dvec3 Camera::directionOfProjection() const {
  const glm::dvec3 d = focalPoint - position;
  const double l = glm::length(d);
  return l > 0 ? d / l : glm::dvec3(0, 0, -1);
}

double Camera::distance() const { return glm::length(focalPoint - position); }

void Camera::resetClippingRange(const Bounds& bounds, double nearTolerance) {
  if (bounds.empty()) return;
  // Signed distance in front of the plane through the eye, normal = direction of
  // projection (VTK: plane coefficients -viewPlaneNormal through the position).
  const glm::dvec3 dop = -viewBasis(position, focalPoint, transformUp()).normal;
  double range[2] = {glm::dot(dop, bounds.lo - position), 1e-18};
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner{(k & 1) ? bounds.hi.x : bounds.lo.x,
                            (k & 2) ? bounds.hi.y : bounds.lo.y,
                            (k & 4) ? bounds.hi.z : bounds.lo.z};
    const double d = glm::dot(dop, corner - position);
    range[0] = std::min(range[0], d);
    range[1] = std::max(range[1], d);
  }
  // A flat box (an image) would give a zero range: keep at least a tenth of the view
  // height between near and far.
  const double minGap = parallel ? 0.1 * parallelScale
                                 : 0.2 * std::tan(0.5 * radians(viewAngle)) * range[1];
  if (range[1] - range[0] < minGap) {
    const double grow = minGap - range[1] + range[0];
    range[1] += 0.5 * grow;
    range[0] -= 0.5 * grow;
  }
  if (range[0] < 0.0) range[0] = 0.0;  // what lies behind the eye does not count
  // Breathing room: 1% plus VTK's ClippingRangeExpansion (0.5) of the range, applied
  // to near first and then, with the new near, to far, exactly as VTK 9.1 does.
  constexpr double kExpansion = 0.5;
  range[0] = 0.99 * range[0] - (range[1] - range[0]) * kExpansion;
  range[1] = 1.01 * range[1] + (range[1] - range[0]) * kExpansion;
  if (range[0] >= range[1]) range[0] = 0.01 * range[1];
  // Depth-buffer resolution: near may not be closer than a fraction of far.
  if (range[0] < nearTolerance * range[1]) range[0] = nearTolerance * range[1];
  nearClip = range[0];
  farClip = range[1];
}

glm::dmat4 Camera::viewMatrix() const {
  const Basis b = viewBasis(position, focalPoint, transformUp());
  glm::dmat4 m(1.0);  // glm is column-major: m[column][row]
  const glm::dvec3 rows[3] = {b.right, b.up, b.normal};
  for (int r = 0; r < 3; ++r) {
    m[0][r] = rows[r].x;
    m[1][r] = rows[r].y;
    m[2][r] = rows[r].z;
    m[3][r] = -glm::dot(rows[r], position);
  }
  return m;
}

glm::dmat4 Camera::projectionMatrix(double aspect) const {
  const double n = nearClip, f = farClip;
  glm::dmat4 m(0.0);
  if (parallel) {
    // glOrtho(-s·aspect, s·aspect, -s, s, n, f).
    m[0][0] = 1.0 / (parallelScale * aspect);
    m[1][1] = 1.0 / parallelScale;
    m[2][2] = -2.0 / (f - n);
    m[3][2] = -(f + n) / (f - n);
    m[3][3] = 1.0;
  } else {
    // glFrustum with the vertical angle: the near-plane half-height is n·tan(angle/2).
    const double cot = 1.0 / std::tan(0.5 * radians(viewAngle));
    m[0][0] = cot / aspect;
    m[1][1] = cot;
    m[2][2] = (n + f) / (n - f);
    m[3][2] = 2.0 * n * f / (n - f);
    m[2][3] = -1.0;
  }
  return m;
}

Ray Camera::pixelRay(int i, int j, int width, int height) const {
  const Basis b = viewBasis(position, focalPoint, transformUp());
  const double aspect = double(width) / double(height);
  // NDC of the pixel centre; j = 0 is the top row (y = +1).
  const double x = 2.0 * (i + 0.5) / width - 1.0;
  const double y = 1.0 - 2.0 * (j + 0.5) / height;
  Ray ray;
  if (parallel) {
    ray.origin = position + b.right * (x * parallelScale * aspect) + b.up * (y * parallelScale);
    ray.direction = -b.normal;
    ray.tNear = nearClip;
    ray.tFar = farClip;
  } else {
    const double t = std::tan(0.5 * radians(viewAngle));
    // Eye-space direction with z = -1: its length is 1/cos of the angle to the axis.
    const glm::dvec3 eyeDir{x * t * aspect, y * t, -1.0};
    const double len = glm::length(eyeDir);
    ray.origin = position;
    ray.direction = (b.right * eyeDir.x + b.up * eyeDir.y + b.normal * eyeDir.z) / len;
    ray.tNear = nearClip * len;
    ray.tFar = farClip * len;
  }
  return ray;
}

}  // namespace ptvr
