#pragma once
// What the brick tests measure on meshes: volumes, boundary area off a box, the field at a
// point (brute-force location), and a grid turned off the axes so that planes cut cells.
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/TetMesh.h"
#include "sort/testing/SyntheticMeshes.h"

namespace ptvr::test {

inline double totalVolume(const TetMesh& m) {
  double v = 0;
  for (double x : m.signedVolumes()) v += std::abs(x);
  return v;
}

// The area of m's boundary faces that do not lie on a face of the box [lo, hi] (world;
// a face lies on it when its three vertices are within `eps` of one box plane).
inline double boundaryAreaOffBox(const TetMesh& m, const glm::dvec3& lo, const glm::dvec3& hi,
                                 double eps) {
  double area = 0;
  for (const BoundaryFace& f : m.boundaryFaces()) {
    const auto slots = faceSlots(f.face);
    std::array<glm::dvec3, 3> p;
    for (int k = 0; k < 3; ++k) p[std::size_t(k)] = m.worldPosition(m.tets[f.cell][std::size_t(slots[std::size_t(k)])]);
    bool onBox = false;
    for (int a = 0; a < 3 && !onBox; ++a)
      for (double plane : {lo[a], hi[a]}) {
        bool all = true;
        for (const auto& q : p) all &= std::abs(q[a] - plane) <= eps;
        onBox |= all;
      }
    if (!onBox) area += 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
  }
  return area;
}

// The mapped field of m at world point x, by barycentric interpolation in the cell that
// holds it (the one with the largest smallest barycentric coordinate), or none outside
// (smallest coordinate below -tol).
inline std::optional<double> fieldAt(const TetMesh& m, const glm::dvec3& x, double tol = 1e-9) {
  double best = -1e300, value = 0;
  for (const Tet& t : m.tets) {
    const glm::dvec3 a = m.worldPosition(t[0]), b = m.worldPosition(t[1]), c = m.worldPosition(t[2]),
                     d = m.worldPosition(t[3]);
    const double v = glm::dot(b - a, glm::cross(c - a, d - a));
    if (v == 0) continue;
    const double l1 = glm::dot(x - a, glm::cross(c - a, d - a)) / v;
    const double l2 = glm::dot(b - a, glm::cross(x - a, d - a)) / v;
    const double l3 = glm::dot(b - a, glm::cross(c - a, x - a)) / v;
    const double l0 = 1 - l1 - l2 - l3;
    const double worst = std::min({l0, l1, l2, l3});
    if (worst > best) {
      best = worst;
      const auto& f = m.arrays[0].values;
      value = l0 * f[t[0]] + l1 * f[t[1]] + l2 * f[t[2]] + l3 * f[t[3]];
    }
  }
  if (best < -tol) return std::nullopt;
  return value;
}

// testing::turnedBenchGrid(n) (axis planes cut its cells), with the bench field, or a
// linear field when `linear` (2x − y + 3z, exact under linear interpolation).
inline TetMesh turnedGrid(int n, bool linear = false) {
  TetMesh m = testing::turnedBenchGrid(n);
  if (linear)
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
      const glm::dvec3 w = m.worldPosition(std::uint32_t(v));
      m.arrays[0].values[v] = float(2 * w.x - w.y + 3 * w.z);
    }
  m.sourcePath = "<turnedGrid>";
  return m;
}

}  // namespace ptvr::test
