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

}  // namespace ptvr::test
