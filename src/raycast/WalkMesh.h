#pragma once
// The mesh as the raycast walk reads it, in float: per vertex its position (normalised:
// (local − centre)/radius, so the mesh fits the unit sphere whatever its size or place)
// and scalar in one 16-byte record, per cell its four vertex ids and, per face, the
// neighbour across it with the face of the neighbour it enters by (one 32-bit word: a
// step gathers one cell record, one neighbour record and the one vertex the next cell
// adds). Built once per mesh and array. GL-free.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/TetMesh.h"
#include "reference/BoundaryTriangles.h"

namespace ptvr::raycast {

// neighbour word: (cell << 2) | face of that cell; kNoCell on the boundary (and for faces
// whose neighbour repeats a vertex, where adjacency cannot be followed).
inline constexpr std::uint32_t kNoCell = 0xffffffffu;
// Cells are numbered in 30 bits (the neighbour word keeps 2 for the face).
inline constexpr std::size_t kMaxCells = std::size_t(1) << 30;

struct WalkMesh {
  // One 32-byte record per cell: a step reads one cache line for both.
  struct Cell {
    glm::uvec4 vertices;  // vertex ids
    glm::uvec4 next;      // neighbour word per face
  };
  std::vector<glm::vec4> vertices;  // xyz normalised position, w scalar
  std::vector<Cell> cells;
  std::vector<reference::BoundaryTriangle> boundary;  // entering = all edge tests negative
  std::vector<glm::vec3> boundaryNormals;  // outward (v1 − v0)×(v2 − v0), normalised space
  std::size_t skippedBoundaryFaces = 0;
  glm::dvec3 centre{0.0};  // local (origin-relative) coordinates of the normalised origin
  double radius = 1.0;     // normalised length 1 = `radius` world units

  // Throws Error naming the mesh and the limit when it has more cells than kMaxCells.
  static WalkMesh build(const TetMesh& mesh, std::size_t array);
  // Replaces the scalars only (a time step with the same topology).
  void setScalars(const std::vector<float>& values);
  // The walk through the visible cells alone (empty-space skipping): this mesh with every
  // face into a culled cell closed (kNoCell), and as its boundary the faces of visible
  // cells on the mesh boundary or against a culled cell, oriented out of the visible cell.
  // A ray then leaves at the first culled cell and is re-entered by Embree at the next
  // visible one, instead of stepping through every culled cell between. `mesh`: the
  // TetMesh this was built from; `visible`: one byte per cell.
  WalkMesh visiblePart(const TetMesh& mesh, const std::vector<std::uint8_t>& visible) const;
};

}  // namespace ptvr::raycast
