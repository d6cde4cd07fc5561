#include "reference/BoundaryTriangles.h"

#include <algorithm>
#include <unordered_map>

namespace ptvr::reference {

namespace {

// A flat (zero-volume) cell says nothing about which side of its boundary face is
// outside. The boundary surface does: neighbouring boundary triangles run through their
// shared edge in opposite directions, so orientation spreads from the faces of proper
// cells across each edge to the faces of flat ones.
void orientFlatCellFaces(std::vector<BoundaryTriangle>& tris, std::vector<char>& oriented) {
  if (std::all_of(oriented.begin(), oriented.end(), [](char o) { return o != 0; })) return;
  auto key = [](std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
  };
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> byEdge;
  for (std::uint32_t i = 0; i < tris.size(); ++i)
    for (int k = 0; k < 3; ++k) byEdge[key(tris[i].v[k], tris[i].v[(k + 1) % 3])].push_back(i);
  std::vector<std::uint32_t> queue;
  for (std::uint32_t i = 0; i < tris.size(); ++i)
    if (oriented[i]) queue.push_back(i);
  while (!queue.empty()) {
    const std::uint32_t i = queue.back();
    queue.pop_back();
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tris[i].v[k], b = tris[i].v[(k + 1) % 3];
      for (std::uint32_t j : byEdge[key(a, b)]) {
        if (oriented[j]) continue;
        auto& v = tris[j].v;
        // j must run b→a; flip it if it runs a→b.
        for (int m = 0; m < 3; ++m)
          if (v[m] == a && v[(m + 1) % 3] == b) {
            std::swap(v[1], v[2]);
            break;
          }
        oriented[j] = 1;
        queue.push_back(j);
      }
    }
  }
}

}  // namespace

std::vector<BoundaryTriangle> orientedBoundaryTriangles(const TetMesh& mesh, std::size_t& skipped) {
  return orientedFaceTriangles(mesh, mesh.boundaryFaces(), skipped);
}

std::vector<BoundaryTriangle> orientedFaceTriangles(const TetMesh& mesh, std::span<const BoundaryFace> faces,
                                                    std::size_t& skipped) {
  const auto& volumes = mesh.signedVolumes();
  std::vector<BoundaryTriangle> tris;
  std::vector<char> oriented;
  tris.reserve(faces.size());
  for (const auto& bf : faces) {
    const Tet& t = mesh.tets[bf.cell];
    if (repeatsVertex(t)) {  // zero volume and no usable adjacency: never entered
      ++skipped;
      continue;
    }
    const auto s = faceSlots(bf.face);
    BoundaryTriangle tri{{t[s[0]], t[s[1]], t[s[2]]}, bf.cell, bf.face};
    // Slot order has the normal pointing away from the cell for positive volume; entering
    // is then "all edge tests negative". Inverted cells are flipped to match.
    const double vol = volumes[bf.cell];
    if (vol < 0) std::swap(tri.v[1], tri.v[2]);
    tris.push_back(tri);
    oriented.push_back(vol != 0.0);
  }
  orientFlatCellFaces(tris, oriented);
  std::vector<BoundaryTriangle> kept;
  kept.reserve(tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i) {
    if (oriented[i])
      kept.push_back(tris[i]);
    else
      ++skipped;
  }
  return kept;
}

}  // namespace ptvr::reference
