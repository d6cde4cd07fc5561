#pragma once
// The scene most renderer tests start from: the whole mesh as Camera::reset frames it,
// turned by an azimuth and an elevation, the clipping range fitted to the bounds.
#include "core/Camera.h"
#include "core/TetMesh.h"
#include "render/Scene.h"

namespace ptvr::test {

inline Scene turnedScene(const TetMesh& mesh, int size, double azimuth, double elevation,
                         bool parallel = false) {
  Scene s;
  s.mesh = &mesh;
  s.width = s.height = size;
  s.camera = Camera::reset(mesh.bounds());
  s.camera.azimuth(azimuth);
  s.camera.elevation(elevation);
  s.camera.orthogonalizeViewUp();
  s.camera.parallel = parallel;
  s.camera.resetClippingRange(mesh.bounds());
  return s;
}

// The eye inside a mesh that fills the unit cube, looking down and across it, the near
// plane 0.01 ahead: cells around the eye and cells crossing the near plane.
inline void eyeInsideTheUnitCube(Camera& c) {
  c.position = glm::dvec3(0.4, 0.55, 0.45);
  c.focalPoint = glm::dvec3(0.9, 0.3, 0.1);
  c.viewUp = glm::dvec3(0, 0, 1);
  c.orthogonalizeViewUp();
  c.viewAngle = 60;
  c.nearClip = 0.01;
  c.farClip = 10;
}

}  // namespace ptvr::test
