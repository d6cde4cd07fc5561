#pragma once
// Meshes built in code for the sorter tests and benchmarks.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/vec3.hpp>

#include "core/TetMesh.h"

namespace ptvr::testing {

// nx × ny × nz unit cubes (scaled by `spacing`), each split into the six Kuhn
// (Freudenthal) tetrahedra around its main diagonal: tet p runs from corner (0,0,0) to
// (1,1,1) stepping along the axes in permutation p. Every cube uses the same split, so
// faces match across cubes; all eight corners of a cube lie on one sphere, so this is a
// (degenerate) Delaunay triangulation, which MPVO orders without cycles from any eye.
// `keep(i, j, k)` drops cubes (for non-convex meshes); the default keeps all.
inline TetMesh kuhnGrid(int nx, int ny, int nz, double spacing = 1.0,
                        glm::dvec3 corner = glm::dvec3(0.0),
                        const std::function<bool(int, int, int)>& keep = {}) {
  auto vid = [&](int i, int j, int k) {
    return static_cast<std::uint32_t>((k * (ny + 1) + j) * (nx + 1) + i);
  };
  std::vector<glm::dvec3> world;
  world.reserve(std::size_t(nx + 1) * std::size_t(ny + 1) * std::size_t(nz + 1));
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) world.push_back(corner + spacing * glm::dvec3(i, j, k));
  static constexpr int kPerm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                      {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  TetMesh m;
  m.tets.reserve(6 * std::size_t(nx) * std::size_t(ny) * std::size_t(nz));
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (keep && !keep(i, j, k)) continue;
        for (const auto& p : kPerm) {
          std::array<int, 3> at{i, j, k};
          Tet t{};
          t[0] = vid(at[0], at[1], at[2]);
          for (int s = 0; s < 3; ++s) {
            ++at[static_cast<std::size_t>(p[s])];
            t[static_cast<std::size_t>(s + 1)] = vid(at[0], at[1], at[2]);
          }
          m.tets.push_back(t);
        }
      }
  m.setWorldPositions(world);
  m.arrays.push_back({"x", std::vector<float>(world.size(), 0.f)});
  for (std::size_t v = 0; v < world.size(); ++v) m.arrays[0].values[v] = float(world[v].x);
  m.sourcePath = "<kuhnGrid>";
  return m;
}

// The grid `ptvr_make_grid N` writes: kuhnGrid(n, n, n) with the scalar 'field' = a
// radial falloff from the centre plus two waves, in [0,1]-ish.
inline TetMesh benchGrid(int n) {
  TetMesh mesh = kuhnGrid(n, n, n);
  const double c = 0.5 * double(n);
  auto& field = mesh.arrays[0];
  field.name = "field";
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
    const glm::dvec3 p = mesh.worldPosition(std::uint32_t(v));
    const double r = glm::length(p - glm::dvec3(c)) / c;  // 0 at the centre, ~1.7 at corners
    const double wave = std::sin(6.0 * p.x / c) * std::cos(5.0 * p.y / c) * std::sin(4.0 * p.z / c);
    field.values[v] = float(std::exp(-2.0 * r * r) + 0.25 * wave);
  }
  return mesh;
}

// benchGrid(n) turned by 20° about z, then 35° about x: no plane of vertices is
// axis-aligned, so axis-aligned cuts (bricks) clip cells everywhere.
inline TetMesh turnedBenchGrid(int n) {
  TetMesh m = benchGrid(n);
  const glm::dmat4 r = glm::rotate(glm::rotate(glm::dmat4(1.0), 0.61, glm::dvec3(1, 0, 0)), 0.35,
                                   glm::dvec3(0, 0, 1));
  std::vector<glm::dvec3> world(m.vertexCount());
  for (std::size_t v = 0; v < world.size(); ++v)
    world[v] = glm::dvec3(r * glm::dvec4(m.worldPosition(std::uint32_t(v)), 1.0));
  m.setWorldPositions(world);
  m.invalidate();
  return m;
}

// A cubic Kuhn grid with about `cells` cells (6k³), built once per size and kept for the
// life of the process: the benchmarks' meshes.
inline const TetMesh& kuhnGridWithAbout(std::int64_t cells) {
  static std::map<std::int64_t, std::unique_ptr<TetMesh>> meshes;
  auto& m = meshes[cells];
  if (!m) {
    const int k = std::max(1, int(std::lround(std::cbrt(double(cells) / 6.0))));
    m = std::make_unique<TetMesh>(kuhnGrid(k, k, k));
  }
  return *m;
}

// Three tetrahedra around the edge AB (A, B on the z axis), pairwise sharing a face,
// with geometry folded so that from `cycleEye()` the face orientations form the cycle
// 0 -> 1 -> 2 -> 0: no order satisfies all three faces.
inline TetMesh threeCellCycle() {
  const std::uint32_t A = 0, B = 1, C = 2, D = 3, E = 4;
  TetMesh m;
  m.setWorldPositions({{0, 0, -1}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 1, 0}});
  m.tets = {{A, B, C, D}, {A, B, D, E}, {A, B, E, C}};
  m.sourcePath = "<threeCellCycle>";
  return m;
}
inline glm::dvec3 cycleEye() { return {-2.0, 1.0, 0.3}; }

}  // namespace ptvr::testing
