#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/TetMesh.h"

namespace ptvr {

// Quirks of a mesh that need more than TetMesh::quality(): coincident vertices (e.g.
// the periodic seam of Oxygen Post, where the j=0 and j=75 planes are the same points)
// and the boundary faces that exist only because of them.
struct SeamInfo {
  std::size_t duplicateVertices = 0;   // vertices at the position of an earlier vertex
  std::size_t seamBoundaryFaces = 0;   // boundary faces whose 3 vertices all have a twin
};
SeamInfo findSeams(const TetMesh& mesh);

// Coincident vertices: rep[v] is the smallest vertex at v's position (the float offsets,
// which share one origin, compared exactly); vertices with skip[v] set are left alone
// (rep[v] = v). `skip` is empty or has one entry per vertex. O(V log V).
std::vector<std::uint32_t> coincidentVertexGroups(const TetMesh& mesh, std::span<const char> skip = {});

// The text `ptvr info` prints: path, format, counts, arrays with ranges (constant ones
// flagged), time steps, bounds, boundary faces, convexity, orientation, degenerate and
// repeated-vertex cells, non-manifold faces, duplicate and unused vertices, and the
// reader's notes. One "label: value" line each, labels aligned.
std::string describeMesh(const TetMesh& mesh);

}  // namespace ptvr
