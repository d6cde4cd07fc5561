#pragma once
// Scenes the hapt GL tests share (HaptRendererGLTest, HaptFrameGLTest): a Kuhn-split cube
// block far from the origin, drawn with a constant colour and attenuation.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "../common/TestScene.h"
#include "core/TetMesh.h"
#include "core/TransferFunction.h"
#include "render/Scene.h"
#include "sort/testing/SyntheticMeshes.h"

namespace ptvr::hapt_test {

// n³ unit cubes, each split into 6 tetrahedra around its main diagonal (Kuhn), offset far
// from the world origin to exercise the camera-relative transform.
inline TetMesh cubeBlock(int n, glm::dvec3 offset) {
  // The unit cube at `offset` in n³ Kuhn cells, the same builder the sorter tests use.
  TetMesh m = ptvr::testing::kuhnGrid(n, n, n, 1.0 / double(n), offset);
  std::vector<glm::dvec3> world;
  for (std::size_t v = 0; v < m.vertexCount(); ++v) world.push_back(m.worldPosition(std::uint32_t(v)));
  PointArray a{"x", {}};
  for (const auto& w : world) a.values.push_back(float(w.x - offset.x));
  m.arrays = {a};
  return m;
}

inline Scene makeScene(const TetMesh& mesh, bool parallel, double tau, glm::dvec3 colour) {
  Scene s = test::turnedScene(mesh, 96, 30, 20, parallel);
  s.tf = TransferFunction({{-10, colour, tau}, {10, colour, tau}}, 1.0);
  return s;
}

}  // namespace ptvr::hapt_test
