#pragma once
// The boundary triangles of a tetrahedral mesh, oriented so that a ray enters the mesh
// through one when all three edge tests of RayEdgeTest.h are negative (equivalently, its
// normal (v1 − v0)×(v2 − v0) points out of the mesh). Shared by the reference ray caster
// and the raycast renderer, so both enter the mesh through the same faces. GL-free.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/TetMesh.h"

namespace ptvr::reference {

struct BoundaryTriangle {
  std::array<std::uint32_t, 3> v;  // global vertex ids, ordered so entering = all negative
  std::uint32_t cell;
  std::uint8_t face;
};

// Every usable boundary face of `mesh` as an oriented triangle. Faces left out (counted
// in `skipped`): those of cells that repeat a vertex (no usable adjacency), and those of
// flat cells whose orientation could not be taken from a neighbouring boundary face.
std::vector<BoundaryTriangle> orientedBoundaryTriangles(const TetMesh& mesh, std::size_t& skipped);

// The same for any faces of `mesh` (cell, face): each oriented away from its cell, so a ray
// entering the cell through it sees all edge tests negative (raycast's visible part: the
// faces of visible cells on the boundary or against culled cells).
std::vector<BoundaryTriangle> orientedFaceTriangles(const TetMesh& mesh, std::span<const BoundaryFace> faces,
                                                    std::size_t& skipped);

}  // namespace ptvr::reference
