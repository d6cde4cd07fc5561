#pragma once
// Scenes the walking renderers' tests share (the reference's and raycast's): transfer
// functions with and without breakpoints, and a scene framing a mesh.
#include <glm/vec3.hpp>

#include "core/Camera.h"
#include "core/TetMesh.h"
#include "core/TransferFunction.h"
#include "render/Scene.h"

namespace ptvr::reference::test {

inline const glm::dvec3 kColour(0.2, 0.6, 0.9);

// One colour, one opacity (no breakpoint inside the range).
inline TransferFunction constantTf(double opacity, double unit = 1.0) {
  return TransferFunction({{0.0, kColour, opacity}, {1.0, kColour, opacity}}, unit);
}

// Breakpoints and a narrow opacity peak: every segment is split several times.
inline TransferFunction peakTf() {
  return TransferFunction({{0.0, {0, 0, 1}, 0.1},
                           {0.3, {0, 1, 0}, 0.3},
                           {0.45, {1, 1, 0}, 2.0},
                           {0.55, {1, 0, 0}, 0.0},
                           {0.8, {0.5, 0.5, 0.5}, 0.9},
                           {1.0, {1, 1, 1}, 0.4}});
}

// `mesh` under `tf` at w x h, the camera reset to its bounds.
inline Scene sceneFor(const TetMesh& mesh, const TransferFunction& tf, int w, int h) {
  Scene s;
  s.mesh = &mesh;
  s.tf = tf;
  s.width = w;
  s.height = h;
  s.camera = Camera::reset(mesh.bounds());
  return s;
}

// sceneFor, the camera turned by an azimuth and an elevation, the clipping range refitted.
inline Scene turnedSceneFor(const TetMesh& mesh, const TransferFunction& tf, int w, int h, double azimuth,
                            double elevation) {
  Scene s = sceneFor(mesh, tf, w, h);
  s.camera.azimuth(azimuth);
  s.camera.elevation(elevation);
  s.camera.orthogonalizeViewUp();
  s.camera.resetClippingRange(mesh.bounds());
  return s;
}

// The eye inside the 3×3×3 grid of unit cubes at the origin, looking across it, the near
// plane 0.3 ahead.
inline void eyeInsideTheCubes(Camera& c) {
  c.position = {1.3, 1.6, 1.4};
  c.focalPoint = {2.5, 2.0, 0.5};
  c.viewUp = {0, 0, 1};
  c.orthogonalizeViewUp();
  c.viewAngle = 70;
  c.nearClip = 0.3;
  c.farClip = 100;
}

// The eye inside ringMesh (TestMeshes.h), in one of its cubes, looking across the hole.
inline void eyeInsideTheRing(Camera& c) {
  c.position = {-1.0, -1.1, 0.1};
  c.focalPoint = {1.0, 1.0, 0.0};
  c.viewUp = {0, 0, 1};
  c.orthogonalizeViewUp();
  c.viewAngle = 80;
  c.nearClip = 0.05;
  c.farClip = 50;
}

}  // namespace ptvr::reference::test
