#pragma once
// Meshes and views the stage tests share: a Kuhn-split cube with s = x in [0, 1], a
// transfer function opaque only on (0.4, 0.6) of it, and the camera that frames the cube.
#include <glm/gtc/matrix_transform.hpp>

#include "core/Camera.h"
#include "core/TetMesh.h"
#include "core/TransferFunction.h"
#include "sort/testing/SyntheticMeshes.h"

namespace ptvr::test {

// The unit cube in n³ Kuhn-split cubes: 6n³ cells, s = x in [0, 1].
inline TetMesh unitCube(int n) { return ptvr::testing::kuhnGrid(n, n, n, 1.0 / double(n)); }

// Opacity only where 0.4 < s < 0.6: about a fifth of the cube's cells are visible.
inline TransferFunction slabTf(double opacity = 1.0, glm::dvec3 rgb = glm::dvec3(1.0)) {
  return TransferFunction({{0.0, rgb, 0.0}, {0.4, rgb, 0.0}, {0.5, rgb, opacity}, {0.6, rgb, 0.0},
                           {1.0, rgb, 0.0}});
}

inline Camera framing(const TetMesh& mesh, double azimuth = 30, double elevation = 20) {
  Camera camera = Camera::reset(mesh.bounds());
  camera.azimuth(azimuth);
  camera.elevation(elevation);
  camera.orthogonalizeViewUp();
  camera.resetClippingRange(mesh.bounds());
  return camera;
}

// Mesh-local (offset) coordinates to clip space, as the renderers compute it.
inline glm::dmat4 localToClip(const TetMesh& mesh, const Camera& camera, double aspect = 1.0) {
  return camera.projectionMatrix(aspect) * camera.viewMatrix() *
         glm::translate(glm::dmat4(1.0), mesh.origin);
}

}  // namespace ptvr::test
