#pragma once
// Small meshes and independent answers for the reference renderer's tests: analytic chord
// lengths through convex shapes, and a brute-force march along a ray that only uses
// point location (no adjacency, no boundary faces).
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include <algorithm>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/Camera.h"
#include "core/TetMesh.h"
#include "core/TransferFunction.h"

namespace ptvr::reference::test {

inline double signedVolume(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                           const glm::dvec3& d) {
  return glm::dot(b - a, glm::cross(c - a, d - a)) / 6.0;
}

inline TetMesh meshFrom(const std::vector<glm::dvec3>& world, std::vector<Tet> tets,
                        const std::function<double(const glm::dvec3&)>& scalar, bool orient = true) {
  TetMesh m;
  m.setWorldPositions(world);
  if (orient)
    for (auto& t : tets)
      if (signedVolume(world[t[0]], world[t[1]], world[t[2]], world[t[3]]) < 0) std::swap(t[2], t[3]);
  m.tets = std::move(tets);
  PointArray a{"s", {}};
  for (const auto& p : world) a.values.push_back(static_cast<float>(scalar(p)));
  m.arrays.push_back(std::move(a));
  m.validate();
  return m;
}

// Cubes of size h at lo + h·(i, j, k) for every (i, j, k) < n with keep(i, j, k), each split
// into the 6 tetrahedra of the Kuhn (Freudenthal) subdivision, which conforms across cubes.
inline TetMesh cubeGridMesh(glm::ivec3 n, glm::dvec3 lo, double h,
                            const std::function<bool(int, int, int)>& keep,
                            const std::function<double(const glm::dvec3&)>& scalar) {
  auto id = [&](int i, int j, int k) { return std::uint32_t((k * (n.y + 1) + j) * (n.x + 1) + i); };
  std::vector<glm::dvec3> world;
  for (int k = 0; k <= n.z; ++k)
    for (int j = 0; j <= n.y; ++j)
      for (int i = 0; i <= n.x; ++i) world.push_back(lo + h * glm::dvec3(i, j, k));
  static constexpr int kPerm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::vector<Tet> tets;
  for (int k = 0; k < n.z; ++k)
    for (int j = 0; j < n.y; ++j)
      for (int i = 0; i < n.x; ++i) {
        if (!keep(i, j, k)) continue;
        for (const auto& p : kPerm) {
          glm::ivec3 c(i, j, k);
          Tet t;
          t[0] = id(c.x, c.y, c.z);
          for (int s = 0; s < 3; ++s) {
            c[p[s]] += 1;
            t[s + 1] = id(c.x, c.y, c.z);
          }
          tets.push_back(t);
        }
      }
  return meshFrom(world, std::move(tets), scalar);
}

// The smooth field the walk tests map over their cube grids.
inline double wavyField(const glm::dvec3& p) {
  return 0.5 + 0.3 * std::sin(2 * p.x) * std::cos(1.5 * p.y) + 0.1 * p.z;
}

// A 3×3×1 ring of unit cubes around the z axis (the middle one missing), centred on the
// origin: rays see the mesh, the hole, the mesh.
inline TetMesh ringMesh(const std::function<double(const glm::dvec3&)>& scalar = wavyField) {
  return cubeGridMesh({3, 3, 1}, {-1.5, -1.5, -0.5}, 1.0, [](int i, int j, int) { return !(i == 1 && j == 1); },
                      scalar);
}

// A C of 3×3×2 unit cubes (the middle row open on one side), centred on the origin.
inline TetMesh cShapedMesh() {
  return cubeGridMesh({3, 3, 2}, {-1.5, -1.5, -1}, 1.0, [](int i, int j, int) { return !(j == 1 && i >= 1); },
                      [](const glm::dvec3& p) { return 0.5 + 0.25 * p.x - 0.2 * p.y * p.z; });
}

// Convex polyhedron as half-spaces n·x ≤ h.
struct HalfSpace {
  glm::dvec3 n;
  double h;
};

inline std::vector<HalfSpace> boxPlanes(const glm::dvec3& lo, const glm::dvec3& hi) {
  std::vector<HalfSpace> p;
  for (int k = 0; k < 3; ++k) {
    glm::dvec3 e(0.0);
    e[k] = 1;
    p.push_back({e, hi[k]});
    p.push_back({-e, -lo[k]});
  }
  return p;
}

inline std::vector<HalfSpace> tetPlanes(const std::array<glm::dvec3, 4>& v) {
  std::vector<HalfSpace> p;
  for (int f = 0; f < 4; ++f) {
    const auto& a = v[(f + 1) % 4];
    const auto& b = v[(f + 2) % 4];
    const auto& c = v[(f + 3) % 4];
    glm::dvec3 n = glm::cross(b - a, c - a);
    if (glm::dot(n, v[f] - a) > 0) n = -n;
    p.push_back({n, glm::dot(n, a)});
  }
  return p;
}

// The part of the ray's [tNear, tFar] inside the polyhedron (slab clipping); {t0, t1}
// with t1 ≤ t0 when the ray misses.
inline std::pair<double, double> clipRay(const Ray& r, const std::vector<HalfSpace>& planes) {
  double t0 = r.tNear, t1 = r.tFar;
  for (const auto& p : planes) {
    const double nd = glm::dot(p.n, r.direction), no = glm::dot(p.n, r.origin);
    if (nd == 0) {
      if (no > p.h) return {0, -1};
      continue;
    }
    const double t = (p.h - no) / nd;
    if (nd > 0)
      t1 = std::min(t1, t);
    else
      t0 = std::max(t0, t);
  }
  return {t0, t1};
}

// Point location over a uniform grid of cell bounding boxes: the brute-force side.
class BruteLocator {
public:
  explicit BruteLocator(const TetMesh& m, int g = 24) : mesh_(m), g_(g) {
    b_ = m.bounds();
    const glm::dvec3 e = b_.extent();
    b_.lo -= 1e-6 * e + 1e-9;
    b_.hi += 1e-6 * e + 1e-9;
    bins_.resize(std::size_t(g) * g * g);
    for (std::uint32_t c = 0; c < m.cellCount(); ++c) {
      glm::dvec3 lo(1e300), hi(-1e300);
      for (auto v : m.tets[c]) {
        lo = glm::min(lo, m.worldPosition(v));
        hi = glm::max(hi, m.worldPosition(v));
      }
      const glm::ivec3 a = bin(lo), b = bin(hi);
      for (int k = a.z; k <= b.z; ++k)
        for (int j = a.y; j <= b.y; ++j)
          for (int i = a.x; i <= b.x; ++i) bins_[(std::size_t(k) * g_ + j) * g_ + i].push_back(c);
    }
  }
  const Bounds& bounds() const { return b_; }

  // Scalar at p, or nothing outside the mesh. tol: barycentric slack.
  std::optional<double> locate(const glm::dvec3& p, double tol = 1e-12) const {
    for (int k = 0; k < 3; ++k)
      if (p[k] < b_.lo[k] || p[k] > b_.hi[k]) return std::nullopt;
    const glm::ivec3 i = bin(p);
    for (auto c : bins_[(std::size_t(i.z) * g_ + i.y) * g_ + i.x]) {
      const auto& t = mesh_.tets[c];
      const glm::dvec3 a = mesh_.worldPosition(t[0]);
      const glm::dmat3 m(mesh_.worldPosition(t[1]) - a, mesh_.worldPosition(t[2]) - a,
                         mesh_.worldPosition(t[3]) - a);
      const double det = glm::determinant(m);
      if (std::abs(det) < 1e-14 * std::pow(glm::length(m[0]) + glm::length(m[1]) + glm::length(m[2]), 3))
        continue;
      const glm::dvec3 w = glm::inverse(m) * (p - a);
      const double w0 = 1 - w.x - w.y - w.z;
      if (w.x >= -tol && w.y >= -tol && w.z >= -tol && w0 >= -tol) {
        const auto& s = mesh_.arrays[0].values;
        return w0 * s[t[0]] + w.x * s[t[1]] + w.y * s[t[2]] + w.z * s[t[3]];
      }
    }
    return std::nullopt;
  }

private:
  glm::ivec3 bin(const glm::dvec3& p) const {
    glm::ivec3 r;
    for (int k = 0; k < 3; ++k)
      r[k] = std::clamp(int((p[k] - b_.lo[k]) / (b_.hi[k] - b_.lo[k]) * g_), 0, g_ - 1);
    return r;
  }
  const TetMesh& mesh_;
  int g_;
  Bounds b_;
  std::vector<std::vector<std::uint32_t>> bins_;
};

// Möller–Trumbore ray/triangle distance (no tie-breaking; tests avoid exact edge hits).
inline std::optional<double> rayTriangle(const Ray& r, const glm::dvec3& a, const glm::dvec3& b,
                                         const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(r.direction, e2);
  const double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-300) return std::nullopt;
  const glm::dvec3 s = r.origin - a;
  const double u = glm::dot(s, p) / det;
  if (u < 0 || u > 1) return std::nullopt;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(r.direction, q) / det;
  if (v < 0 || u + v > 1) return std::nullopt;
  return glm::dot(e2, q) / det;
}

// RK4 march of dI/dt = T·C·τ, dT/dt = −τ·T along the ray with steps ≤ h, reading the scalar
// by point location. The ray is first cut at every crossing with a boundary triangle
// (all triangles tested, no acceleration); each piece between crossings is inside or
// outside as its midpoint says.
inline glm::dvec4 bruteForceRay(const TetMesh& mesh, const BruteLocator& loc,
                                const TransferFunction& tf, const Ray& r, double h) {
  std::vector<double> cuts{r.tNear, r.tFar};
  for (const auto& bf : mesh.boundaryFaces()) {
    const auto& t = mesh.tets[bf.cell];
    const auto s = faceSlots(bf.face);
    if (auto x = rayTriangle(r, mesh.worldPosition(t[s[0]]), mesh.worldPosition(t[s[1]]),
                             mesh.worldPosition(t[s[2]])))
      if (*x > r.tNear && *x < r.tFar) cuts.push_back(*x);
  }
  std::sort(cuts.begin(), cuts.end());
  glm::dvec4 y(0, 0, 0, 1);
  auto point = [&](double t) { return r.origin + t * r.direction; };
  auto rhs = [&](double t, const glm::dvec4& st) {
    auto s = loc.locate(point(t), 1e-7);
    if (!s) return glm::dvec4(0.0);
    const glm::dvec4 c = tf.evaluate(*s);
    const double tau = c.a / tf.unitDistance();
    return glm::dvec4(glm::dvec3(c) * tau * st.w, -tau * st.w);
  };
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double ta = cuts[i], tb = cuts[i + 1];
    if (!(tb > ta) || !loc.locate(point(0.5 * (ta + tb)))) continue;
    const int n = int(std::ceil((tb - ta) / h));
    const double dt = (tb - ta) / n;
    for (int k = 0; k < n; ++k) {
      const double t0 = ta + k * dt;
      const auto k1 = rhs(t0, y), k2 = rhs(t0 + dt / 2, y + dt / 2 * k1),
                 k3 = rhs(t0 + dt / 2, y + dt / 2 * k2), k4 = rhs(t0 + dt, y + dt * k3);
      y += dt / 6 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
  return {glm::dvec3(y), 1 - y.w};
}

}  // namespace ptvr::reference::test
