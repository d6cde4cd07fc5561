#pragma once
// Camera with vtkCamera's semantics, so ptvr images line up with VTK and ParaView:
// position / focal point / view-up in world coordinates, a vertical view angle in
// degrees, parallel (orthographic) projection with a parallel scale (half the view
// height in world units), and a clipping range measured along the direction of
// projection from the camera position.
#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "core/Bounds.h"

namespace ptvr {

struct Ray {
  glm::dvec3 origin;     // perspective: the eye; parallel: the eye shifted in the view plane
  glm::dvec3 direction;  // unit length
  double tNear = 0;      // origin + tNear * direction lies on the near clipping plane
  double tFar = 0;       // origin + tFar * direction lies on the far clipping plane
};

struct Camera {
  glm::dvec3 position{0, 0, 1};
  glm::dvec3 focalPoint{0, 0, 0};
  glm::dvec3 viewUp{0, 1, 0};
  double viewAngle = 30.0;  // degrees, vertical
  bool parallel = false;
  double parallelScale = 1.0;
  double nearClip = 0.01, farClip = 1000.01;

  // vtkRenderer::ResetCamera on a default camera: focal point at the bounds centre,
  // looking along -z, view-up +y, view angle 30°, distance = radius / sin(15°) where
  // radius is half the bounds diagonal; parallel scale = radius; then the clipping
  // range is reset to the bounds.
  // Throws Error for empty bounds. A zero-size box gets radius 0.5, as in VTK.
  static Camera reset(const Bounds& bounds);
  // The same for a viewport of the given aspect (width / height): like VTK, a portrait
  // viewport (aspect < 1) narrows the angle used for the distance so the sphere fits
  // horizontally too.
  static Camera reset(const Bounds& bounds, double aspect);

  // vtkCamera::Azimuth: rotate the position about the view-up through the focal point.
  void azimuth(double degrees);
  // vtkCamera::Elevation: rotate the position about −(direction × view-up) through the
  // focal point, so positive angles move the eye up. Like VTK it leaves view-up alone (the view matrix meanwhile uses the
  // rotated one, see transformUp()): call orthogonalizeViewUp() after.
  void elevation(double degrees);
  // vtkCamera::Zoom: perspective divides the view angle, parallel the parallel scale.
  void zoom(double factor);
  // vtkCamera::OrthogonalizeViewUp: view-up made perpendicular to the direction.
  void orthogonalizeViewUp();
  // vtkRenderer::ResetCameraClippingRange: near/far hug the bounds along the view
  // direction; near is at least farClip * nearTolerance (VTK's default 0.001 for a
  // depth buffer deeper than 16 bits) and never behind the eye. VTK 9.1's rule, checked
  // against it: [n, f] = min/max distance of the 8 corners from the plane through the
  // eye; a gap below 0.2·tan(angle/2)·f (parallel: 0.1·parallelScale) is widened to it;
  // n = max(n, 0); n = 0.99n − 0.5(f − n); f = 1.01f + 0.5(f − n) (with the new n;
  // 0.5 is VTK's ClippingRangeExpansion); n ≥ f gives n = 0.01f; n = max(n, tol·f).
  // Empty bounds leave the range unchanged.
  void resetClippingRange(const Bounds& bounds, double nearTolerance = 0.001);

  glm::dvec3 directionOfProjection() const;  // unit, position -> focal point
  double distance() const;                   // |focal point - position|

  // World -> eye (right-handed, looking down -z), like vtkCamera::GetViewTransformMatrix.
  glm::dmat4 viewMatrix() const;
  // Eye -> clip, OpenGL conventions (NDC z in [-1,1]), aspect = width / height,
  // like vtkCamera::GetProjectionTransformMatrix(aspect, -1, 1).
  glm::dmat4 projectionMatrix(double aspect) const;

  // The ray through the centre of pixel (i, j), j = 0 being the top row, clipped to
  // [nearClip, farClip]: tNear/tFar are distances along the ray from its origin, which
  // is the eye (perspective) or the point on the plane through the eye (parallel).
  Ray pixelRay(int i, int j, int width, int height) const;

  // The view-up the view matrix is built from: viewUp, except right after elevation(),
  // where VTK builds its view transform from the view-up rotated along with the
  // position but keeps the stored view-up unchanged; that transform lasts until the
  // position, focal point or view-up change. This makes elevation(90) followed by
  // orthogonalizeViewUp() well defined, as in VTK.
  glm::dvec3 transformUp() const;

  // Set by elevation(): the camera fields it left and the rotated view-up. Used only
  // while position, focalPoint and viewUp still equal the recorded ones.
  struct ElevatedUp {
    glm::dvec3 position, focalPoint, viewUp, up;
  };
  std::optional<ElevatedUp> elevatedUp;
};

}  // namespace ptvr
