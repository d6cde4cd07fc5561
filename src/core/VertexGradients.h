#pragma once
// Per-vertex scalar gradients for iso-surface normals: the volume-weighted average of the
// (constant) gradients of the cells around each vertex.
//
// Why this and not a least-squares fit over the vertex's neighbours: both are exact for a
// linear field, but this one is one O(cells) pass with no per-vertex 3×3 solve, and a
// sliver or flat cell gets a weight proportional to its (vanishing) volume, so the huge,
// ill-conditioned gradient of a degenerate cell cannot spoil its vertices' normals. A
// least-squares fit has no such safeguard when a vertex's neighbours are nearly coplanar.
// Cells with a repeated vertex or zero volume contribute nothing; a vertex with no
// contributing cell gets a zero gradient (the shading then faces the viewer).
//
// Gradients are in world units (scalar per world unit); positions are the mesh's local
// offsets, which differ from world coordinates by a translation only.
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "core/TetMesh.h"

namespace ptvr {

// Gradient of the linear interpolant of `values` in cell c (zero for a degenerate cell).
glm::dvec3 cellGradient(const TetMesh& mesh, std::span<const float> values, std::size_t c);

// One gradient per vertex. `values` has one scalar per vertex (throws Error otherwise).
std::vector<glm::vec3> computeVertexGradients(const TetMesh& mesh, std::span<const float> values);

}  // namespace ptvr
