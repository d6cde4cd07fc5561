#include "reference/TetRayCaster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <glm/geometric.hpp>

#include "core/Error.h"
#include "reference/RayEdgeTest.h"

namespace ptvr::reference {

namespace {

// Remaining transmittance below which a ray is treated as opaque: the rest of the ray
// can change no channel by more than this.
constexpr double kOpaque = 1e-12;

}  // namespace

TetRayCaster::TetRayCaster(const TetMesh& mesh, std::size_t array, const TransferFunction& tf,
                           const IsoSettings& iso)
    : mesh_(mesh), table_(tf) {
  if (array >= mesh.arrays.size())
    throw Error("reference: " + (mesh.sourcePath.empty() ? "<memory>" : mesh.sourcePath) +
                ": no point array " + std::to_string(array) + " (the mesh has " +
                std::to_string(mesh.arrays.size()) + ")");
  positions_.resize(mesh.vertexCount());
  for (std::size_t v = 0; v < positions_.size(); ++v) positions_[v] = glm::dvec3(mesh.positions[v]);
  const auto& values = mesh.arrays[array].values;
  scalars_.assign(values.begin(), values.end());
  neighbors_ = &mesh.neighbors();
  std::vector<BoundaryTriangle> tris = orientedBoundaryTriangles(mesh, skippedBoundaryFaces_);
  bvh_ = BoundaryBvh(std::move(tris), positions_);
  maxSteps_ = mesh.cellCount() + 64;
  lengthScale_ = std::max(mesh.bounds().radius(), 1e-300);

  drawVolume_ = iso.volume && !table_.empty();
  if (iso.surfaces.empty()) return;  // no gradients without surfaces
  surfaces_ = iso.surfaces;
  std::stable_sort(surfaces_.begin(), surfaces_.end(),
                   [](const IsoSurface& a, const IsoSurface& b) { return a.value < b.value; });
  for (const auto& sf : surfaces_) isoValues_.push_back(sf.value);
  light_ = iso.light;
  if (light_.needsNormals()) {  // unlit surfaces are colour·ambient: no gradients
    const auto& g = mesh.vertexGradients(array);
    gradients_.assign(g.begin(), g.end());
  }
  lightLocal_ = light_.position - mesh.origin;
}

bool TetRayCaster::crossesSurface(double s0, double s1) const {
  if (isoValues_.empty()) return false;
  const double lo = std::min(s0, s1), hi = std::max(s0, s1);
  const auto first = std::lower_bound(isoValues_.begin(), isoValues_.end(), lo);
  return first != isoValues_.end() && *first < hi;
}

void TetRayCaster::crossSurfaces(const Tet& cell, const double bIn[4], const double bOut[4],
                                 double t0, double t1, double s0, double s1, const glm::dvec3& o,
                                 const glm::dvec3& d, double tNear, double tFar,
                                 RayAccumulator& acc, TraceCounters& counters) const {
  // Every value v with min <= v < max, in the order the ray meets them: by u, and equal
  // values in the scene's order (their index in the stable sort).
  const double lo = std::min(s0, s1), hi = std::max(s0, s1);
  const std::size_t first =
      std::size_t(std::lower_bound(isoValues_.begin(), isoValues_.end(), lo) - isoValues_.begin());
  const std::size_t last =
      std::size_t(std::lower_bound(isoValues_.begin(), isoValues_.end(), hi) - isoValues_.begin());
  thread_local std::vector<std::pair<double, std::size_t>> hits;
  hits.clear();
  const double inv = 1.0 / (s1 - s0);
  for (std::size_t i = first; i < last; ++i) hits.emplace_back((isoValues_[i] - s0) * inv, i);
  std::sort(hits.begin(), hits.end());

  const double len = t1 - t0;
  const double ta = std::max(t0, tNear), tb = std::min(t1, tFar);
  auto scalarAt = [&](double t) { return len > 0 ? s0 + (s1 - s0) * ((t - t0) / len) : s0; };
  double tPrev = ta, sPrev = scalarAt(ta);
  for (const auto& [u, i] : hits) {
    const double t = t0 + u * len;
    if (t < tNear) continue;
    if (t > tFar) break;
    const double v = isoValues_[i];
    if (drawVolume_ && t > tPrev) table_.integrate(t - tPrev, sPrev, v, acc);
    tPrev = std::max(tPrev, t);
    sPrev = v;
    // The gradient interpolated at the hit: barycentric coordinates are affine along the
    // segment, so they are those of its ends mixed by u.
    glm::dvec3 gradient(0.0);
    if (!gradients_.empty())
      for (int k = 0; k < 4; ++k) gradient += ((1 - u) * bIn[k] + u * bOut[k]) * gradients_[cell[k]];
    // The eye is on the ray behind the hit (perspective: the camera position; parallel:
    // along −direction of projection), so toward the eye is −d either way.
    const glm::dvec3 toEye = -d;
    const glm::dvec3 toLight = light_.headlight ? toEye : lightLocal_ - (o + t * d);
    acc.addSurface(shadeIsoSurface(surfaces_[i], light_, gradient, toEye, toLight));
    ++counters.isoHits;
    if (acc.transmittance < kOpaque) return;
  }
  if (drawVolume_ && tb > tPrev) table_.integrate(tb - tPrev, sPrev, scalarAt(tb), acc);
}

glm::dvec4 TetRayCaster::trace(const Ray& ray, TraceCounters& counters) const {
  Ray local = ray;
  local.origin = ray.origin - mesh_.origin;
  return traceLocal(local, counters);
}

glm::dvec4 TetRayCaster::traceLocal(const Ray& ray, TraceCounters& counters) const {
  ++counters.rays;
  RayAccumulator acc;
  if ((!drawVolume_ && surfaces_.empty()) || !(ray.tFar > ray.tNear)) return glm::dvec4(0.0);
  const glm::dvec3 d = ray.direction;
  // Measure t from the point of the line nearest the mesh centre (the local origin): the
  // edge tests' cross products then stay small even for a camera far away. Lengths, and
  // so the integral, do not depend on where t starts.
  const glm::dvec3 eye = ray.origin;
  const double shift = -glm::dot(eye, d);
  const glm::dvec3 o = eye + shift * d;
  const double tNear = ray.tNear - shift, tFar = ray.tFar - shift;
  // Every entry along the whole line up to tFar: with the eye inside the mesh the walk
  // starts at the entry behind the eye and discards what lies before tNear.
  thread_local std::vector<BoundaryHit> hits;
  hits.clear();
  bvh_.enteringHits(o, d, tFar, positions_, scalars_, hits);
  std::sort(hits.begin(), hits.end(),
            [](const BoundaryHit& a, const BoundaryHit& b) { return a.t < b.t; });
  const double tol = 1e-9 * lengthScale_;
  double reached = -std::numeric_limits<double>::infinity();
  bool first = true;
  for (const auto& hit : hits) {
    if (hit.t > tFar) break;
    if (hit.t < reached - tol) {
      // In exact arithmetic entries and exits alternate; an entry behind the point the
      // previous walk reached means that walk went wrong (or the mesh overlaps itself).
      ++counters.skippedEntries;
      continue;
    }
    ++counters.entries;
    if (!first) ++counters.reentries;
    first = false;
    reached = std::max(reached, walk(hit, o, d, tNear, tFar, acc, counters));
    if (acc.transmittance < kOpaque || reached >= tFar) break;
  }
  counters.pieces += acc.pieces;
  return {acc.rgb, acc.alpha()};
}

double TetRayCaster::walk(const BoundaryHit& entry, const glm::dvec3& o, const glm::dvec3& d,
                          double tNear, double tFar, RayAccumulator& acc,
                          TraceCounters& counters) const {
  const auto& neighbors = *neighbors_;
  const auto& volumes = mesh_.signedVolumes();
  std::uint32_t cell = entry.cell;
  int fin = entry.face;
  double t0 = entry.t, s0 = entry.scalar;
  for (std::size_t step = 0; step < maxSteps_; ++step) {
    const Tet& g = mesh_.tets[cell];
    glm::dvec3 q[4];
    for (int k = 0; k < 4; ++k) q[k] = positions_[g[k]] - o;
    // Edge tests in slot orientation p→q, p < q: (01, 02, 03, 12, 13, 23).
    OrientedEdge e[6];
    static constexpr int kPair[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (int i = 0; i < 6; ++i) {
      const int a = kPair[i][0], b = kPair[i][1];
      e[i] = orientedEdge(d, q[a], q[b], g[a], g[b]);
    }
    auto edge = [&](int x, int y) -> OrientedEdge {
      static constexpr int kIndex[4][4] = {{-1, 0, 1, 2}, {0, -1, 3, 4}, {1, 3, -1, 5}, {2, 4, 5, -1}};
      const OrientedEdge& r = e[kIndex[x][y]];
      return x < y ? r : OrientedEdge{-r.value, !r.positive};
    };
    struct FaceTest {
      OrientedEdge ab, bc, ca;
    } faces[4];
    for (int f = 0; f < 4; ++f) {
      const auto s = faceSlots(f);
      faces[f] = {edge(s[0], s[1]), edge(s[1], s[2]), edge(s[2], s[0])};
    }
    // The entry face's edges all share one sign (they are the previous cell's exit edges,
    // or the boundary triangle's); the exit face is the one with the other sign.
    bool entrySign;
    const FaceTest& fi = faces[fin];
    if (fi.ab.positive == fi.bc.positive && fi.bc.positive == fi.ca.positive)
      entrySign = fi.ab.positive;
    else
      entrySign = volumes[cell] < 0;
    const bool exitSign = !entrySign;
    int fe = -1;
    for (int f = 0; f < 4; ++f) {
      if (f == fin) continue;
      const FaceTest& ft = faces[f];
      if (ft.ab.positive == exitSign && ft.bc.positive == exitSign && ft.ca.positive == exitSign) {
        fe = f;
        break;
      }
    }
    const double sg = exitSign ? 1.0 : -1.0;
    if (fe < 0) {
      // Only possible for flat or inverted-looking cells with tied signs: take the face
      // whose worst edge test is least wrong.
      ++counters.fallbacks;
      double best = -std::numeric_limits<double>::infinity();
      for (int f = 0; f < 4; ++f) {
        if (f == fin) continue;
        const double m = std::min({sg * faces[f].ab.value, sg * faces[f].bc.value, sg * faces[f].ca.value});
        if (m > best) {
          best = m;
          fe = f;
        }
      }
    }
    const auto s = faceSlots(fe);
    const double w0 = std::max(0.0, sg * faces[fe].bc.value);
    const double w1 = std::max(0.0, sg * faces[fe].ca.value);
    const double w2 = std::max(0.0, sg * faces[fe].ab.value);
    const double w = w0 + w1 + w2;
    double t1 = t0, s1 = s0;
    if (w > 0) {
      t1 = (w0 * glm::dot(d, q[s[0]]) + w1 * glm::dot(d, q[s[1]]) + w2 * glm::dot(d, q[s[2]])) / w;
      s1 = (w0 * scalars_[g[s[0]]] + w1 * scalars_[g[s[1]]] + w2 * scalars_[g[s[2]]]) / w;
    }
    t1 = std::max(t1, t0);
    ++counters.segments;
    // The part of [t0, t1] inside [tNear, tFar]; the scalar is linear in t on the segment.
    const double ta = std::max(t0, tNear), tb = std::min(t1, tFar);
    if (crossesSurface(s0, s1) && tb >= ta) {
      // Barycentric coordinates of the ends from the same edge tests that gave t and s:
      // the entry face's tests carry the entry sign, the exit face's the exit sign.
      double bIn[4] = {0, 0, 0, 0}, bOut[4] = {0, 0, 0, 0};
      const auto si = faceSlots(fin);
      const double v0 = std::max(0.0, -sg * faces[fin].bc.value);
      const double v1 = std::max(0.0, -sg * faces[fin].ca.value);
      const double v2 = std::max(0.0, -sg * faces[fin].ab.value);
      const double v = v0 + v1 + v2;
      if (v > 0) {
        bIn[si[0]] = v0 / v;
        bIn[si[1]] = v1 / v;
        bIn[si[2]] = v2 / v;
      } else {
        bIn[si[0]] = bIn[si[1]] = bIn[si[2]] = 1.0 / 3.0;
      }
      if (w > 0) {
        bOut[s[0]] = w0 / w;
        bOut[s[1]] = w1 / w;
        bOut[s[2]] = w2 / w;
      } else {
        std::copy(bIn, bIn + 4, bOut);
      }
      crossSurfaces(g, bIn, bOut, t0, t1, s0, s1, o, d, tNear, tFar, acc, counters);
    } else if (drawVolume_ && tb > ta) {
      const double len = t1 - t0;
      const double sa = s0 + (s1 - s0) * ((ta - t0) / len);
      const double sb = s0 + (s1 - s0) * ((tb - t0) / len);
      table_.integrate(tb - ta, sa, sb, acc);
    }
    const std::int32_t next = neighbors[cell][fe];
    if (next == kBoundary || t1 >= tFar || acc.transmittance < kOpaque) return t1;
    // The face of `next` we enter through is the one opposite its vertex not on face fe.
    const Tet& n = mesh_.tets[std::uint32_t(next)];
    int nf = -1;
    for (int k = 0; k < 4 && nf < 0; ++k)
      if (n[k] != g[s[0]] && n[k] != g[s[1]] && n[k] != g[s[2]]) nf = k;
    if (nf < 0) return t1;  // repeated vertices: the adjacency cannot be followed
    cell = std::uint32_t(next);
    fin = nf;
    t0 = t1;
    s0 = s1;
  }
  ++counters.stepLimits;
  return t0;
}

}  // namespace ptvr::reference
