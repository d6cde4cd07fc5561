#include "raycast/WalkMesh.h"

#include <algorithm>
#include <string>

#include <glm/geometric.hpp>

#include "core/Error.h"

namespace ptvr::raycast {

namespace {

// Each boundary triangle's (v1 − v0)×(v2 − v0) in the walk's normalised space.
std::vector<glm::vec3> normalsOf(const std::vector<glm::vec4>& vertices,
                                 const std::vector<reference::BoundaryTriangle>& boundary) {
  std::vector<glm::vec3> normals(boundary.size());
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    const auto& v = boundary[i].v;
    const glm::vec3 a(vertices[v[0]]), b(vertices[v[1]]), c(vertices[v[2]]);
    normals[i] = glm::cross(b - a, c - a);
  }
  return normals;
}

}  // namespace

WalkMesh WalkMesh::build(const TetMesh& mesh, std::size_t array) {
  const std::string name = mesh.sourcePath.empty() ? "<memory>" : mesh.sourcePath;
  if (array >= mesh.arrays.size())
    throw Error("raycast: " + name + ": no point array " + std::to_string(array) +
                " (the mesh has " + std::to_string(mesh.arrays.size()) + ")");
  if (mesh.cellCount() >= kMaxCells)
    throw Error("raycast: " + name + ": " + std::to_string(mesh.cellCount()) +
                " cells, over the walk's limit of " + std::to_string(kMaxCells - 1) +
                " (cell ids are 30 bits)");
  WalkMesh w;
  const Bounds& b = mesh.bounds();
  w.centre = b.empty() ? glm::dvec3(0.0) : b.center() - mesh.origin;
  w.radius = std::max(b.radius(), 1e-300);
  const double inv = 1.0 / w.radius;
  const auto& values = mesh.arrays[array].values;
  w.vertices.resize(mesh.vertexCount());
  for (std::size_t v = 0; v < w.vertices.size(); ++v) {
    const glm::dvec3 p = (glm::dvec3(mesh.positions[v]) - w.centre) * inv;
    w.vertices[v] = glm::vec4(glm::vec3(p), values[v]);
  }
  const auto& neighbours = mesh.neighbors();
  w.cells.resize(mesh.cellCount());
  for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
    const Tet& t = mesh.tets[c];
    w.cells[c].vertices = glm::uvec4(t[0], t[1], t[2], t[3]);
    for (int f = 0; f < 4; ++f) {
      const std::int32_t n = neighbours[c][f];
      w.cells[c].next[f] = kNoCell;
      if (n == kBoundary) continue;
      // The face of n we enter by is the one opposite its vertex not on face f of c.
      const Tet& u = mesh.tets[std::size_t(n)];
      const auto s = faceSlots(f);
      for (int k = 0; k < 4; ++k)
        if (u[k] != t[s[0]] && u[k] != t[s[1]] && u[k] != t[s[2]]) {
          w.cells[c].next[f] = (std::uint32_t(n) << 2) | std::uint32_t(k);
          break;
        }
    }
  }
  w.boundary = reference::orientedBoundaryTriangles(mesh, w.skippedBoundaryFaces);
  w.boundaryNormals = normalsOf(w.vertices, w.boundary);
  return w;
}

WalkMesh WalkMesh::visiblePart(const TetMesh& mesh, const std::vector<std::uint8_t>& visible) const {
  WalkMesh w;
  w.vertices = vertices;
  w.centre = centre;
  w.radius = radius;
  w.cells = cells;
  std::vector<BoundaryFace> faces;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (!visible[c]) continue;
    for (int f = 0; f < 4; ++f) {
      const std::uint32_t next = cells[c].next[f];
      const bool intoCulled = next != kNoCell && !visible[next >> 2];
      if (intoCulled) w.cells[c].next[f] = kNoCell;
      // The mesh's own boundary faces, and those into culled cells (not the faces whose
      // neighbour repeats a vertex: the full walk does not cross those either).
      if (intoCulled || mesh.neighbors()[c][f] == kBoundary) faces.push_back({std::uint32_t(c), std::uint8_t(f)});
    }
  }
  w.boundary = reference::orientedFaceTriangles(mesh, faces, w.skippedBoundaryFaces);
  w.boundaryNormals = normalsOf(w.vertices, w.boundary);
  return w;
}

void WalkMesh::setScalars(const std::vector<float>& values) {
  for (std::size_t v = 0; v < vertices.size() && v < values.size(); ++v) vertices[v].w = values[v];
}

}  // namespace ptvr::raycast
