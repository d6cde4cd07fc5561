#include "bricks/PlaneSplit.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <omp.h>

#include "bricks/TetClip.h"

namespace ptvr::bricks {

namespace {

double volume6(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& e) {
  return glm::dot(b - a, glm::cross(c - a, e - a));
}

// |6·volume| / (longest edge)³: 0 for a flat cell, ~0.85 for a regular one.
double shape(const glm::dvec3 (&p)[4], double volume) {
  double longest = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) longest = std::max(longest, glm::length(p[i] - p[j]));
  return longest > 0 ? std::abs(volume) / (longest * longest * longest) : 0;
}

// The input's vertices followed by the new ones (one per cut edge).
struct Vertices {
  const TetMesh& mesh;
  std::vector<glm::vec3> newPositions;
  std::vector<std::vector<float>> newValues;  // per array
  glm::dvec3 at(std::uint32_t v) const {
    return glm::dvec3(v < mesh.vertexCount() ? mesh.positions[v] : newPositions[v - mesh.vertexCount()]);
  }
  float value(std::size_t array, std::uint32_t v) const {
    return v < mesh.vertexCount() ? mesh.arrays[array].values[v] : newValues[array][v - mesh.vertexCount()];
  }
  std::size_t count() const { return mesh.vertexCount() + newPositions.size(); }
};

// One side's cells (ids over Vertices) as a mesh of its own: the vertices it uses, in
// their order (so that the order of ids, which picks the quad diagonals, is kept).
TetMesh compact(const Vertices& vs, std::vector<Tet> tets) {
  const TetMesh& src = vs.mesh;
  std::vector<std::uint32_t> remap(vs.count(), 0);
  for (const Tet& t : tets)
    for (std::uint32_t v : t) remap[v] = 1;
  std::uint32_t next = 0;
  for (auto& r : remap) r = r ? next++ : UINT32_MAX;
  TetMesh out;
  out.origin = src.origin;
  out.sourcePath = src.sourcePath;
  out.times = src.times;
  out.positions.resize(next);
  out.arrays.resize(src.arrays.size());
  for (std::size_t a = 0; a < src.arrays.size(); ++a) {
    out.arrays[a].name = src.arrays[a].name;
    out.arrays[a].values.resize(next);
  }
  for (std::uint32_t v = 0; v < vs.count(); ++v) {
    if (remap[v] == UINT32_MAX) continue;
    out.positions[remap[v]] = glm::vec3(vs.at(v));
    for (std::size_t a = 0; a < src.arrays.size(); ++a) out.arrays[a].values[remap[v]] = vs.value(a, v);
  }
  for (Tet& t : tets)
    for (auto& v : t) v = remap[v];
  out.tets = std::move(tets);
  return out;
}

// Concatenates per-thread lists in thread order: with schedule(static), thread k held the
// k-th contiguous range of cells, so this is the serial order.
template <class T>
std::vector<T> concat(std::vector<std::vector<T>>& parts) {
  std::size_t n = 0;
  for (const auto& p : parts) n += p.size();
  std::vector<T> out;
  out.reserve(n);
  for (auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

// Signed distances of the vertices to the plane, those snapped (PlaneSplit.h) set to 0;
// `snapped` counts them.
std::vector<double> planeDistances(const TetMesh& mesh, const AxisPlane& plane, bool parallel,
                                   std::size_t& snapped) {
  const auto nv = std::int64_t(mesh.vertexCount());
  const auto nc = std::int64_t(mesh.cellCount());
  const int axis = plane.axis;
  std::vector<double> d(static_cast<std::size_t>(nv));
#pragma omp parallel for if (parallel) schedule(static)
  for (std::int64_t v = 0; v < nv; ++v)
    d[std::size_t(v)] = double(mesh.positions[std::size_t(v)][axis]) - double(plane.value);
  // Snapping (see PlaneSplit.h): a vertex that some crossing edge would be cut that close to
  // is taken as on the plane, in every cell around it.
  std::vector<std::uint8_t> snap(std::size_t(nv), 0);
#pragma omp parallel for if (parallel) schedule(static)
  for (std::int64_t c = 0; c < nc; ++c) {
    const Tet& t = mesh.tets[std::size_t(c)];
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const double di = d[t[std::size_t(i)]], dj = d[t[std::size_t(j)]];
        if (di * dj < 0 && std::abs(di) <= SplitResult::kSnapRatio * std::abs(di - dj)) {
#pragma omp atomic write
          snap[t[std::size_t(i)]] = 1;
        }
      }
  }
  for (std::size_t v = 0; v < std::size_t(nv); ++v)
    if (snap[v]) d[v] = 0, ++snapped;
  return d;
}

}  // namespace

std::size_t snappedAt(const TetMesh& mesh, const AxisPlane& plane, bool parallel) {
  std::size_t snapped = 0;
  (void)planeDistances(mesh, plane, parallel, snapped);
  return snapped;
}

SplitResult splitAtPlane(const TetMesh& mesh, const AxisPlane& plane, bool parallel) {
  const auto nv = std::int64_t(mesh.vertexCount());
  const auto nc = std::int64_t(mesh.cellCount());
  const int axis = plane.axis;
  std::size_t snapped = 0;
  const std::vector<double> d = planeDistances(mesh, plane, parallel, snapped);
  auto distances = [&](const Tet& t) {
    return std::array<double, 4>{d[t[0]], d[t[1]], d[t[2]], d[t[3]]};
  };

  // The cut edges, sorted: new vertex nv + k sits on edges[k], whatever the thread count.
  const int threads = parallel ? omp_get_max_threads() : 1;
  std::vector<std::vector<CutEdge>> edgeParts(static_cast<std::size_t>(threads));
#pragma omp parallel for if (parallel) schedule(static) num_threads(threads)
  for (std::int64_t c = 0; c < nc; ++c) {
    const Tet& t = mesh.tets[std::size_t(c)];
    const auto dt = distances(t);
    if (crossesPlane(dt))
      forEachCutEdge(t, dt, [&](CutEdge e) { edgeParts[std::size_t(omp_get_thread_num())].push_back(e); });
  }
  std::vector<CutEdge> edges = concat(edgeParts);
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

  Vertices vs{mesh, std::vector<glm::vec3>(edges.size()),
              std::vector<std::vector<float>>(mesh.arrays.size(), std::vector<float>(edges.size()))};
#pragma omp parallel for if (parallel) schedule(static)
  for (std::int64_t k = 0; k < std::int64_t(edges.size()); ++k) {
    const CutEdge e = edges[std::size_t(k)];
    const double t = d[e.a] / (d[e.a] - d[e.b]);  // d[a] and d[b] have opposite signs
    const glm::dvec3 pa(mesh.positions[e.a]), pb(mesh.positions[e.b]);
    glm::vec3 p(pa + t * (pb - pa));
    p[axis] = plane.value;
    vs.newPositions[std::size_t(k)] = p;
    for (std::size_t a = 0; a < mesh.arrays.size(); ++a) {
      const double va = mesh.arrays[a].values[e.a], vb = mesh.arrays[a].values[e.b];
      vs.newValues[a][std::size_t(k)] = float(va + t * (vb - va));
    }
  }
  auto cutId = [&](CutEdge e) {
    const auto it = std::lower_bound(edges.begin(), edges.end(), e);
    return std::uint32_t(std::size_t(nv) + std::size_t(it - edges.begin()));
  };

  struct Part {
    std::vector<Tet> below, above;
    std::size_t cut = 0, slivers = 0;
    double minShape = 1;
  };
  std::vector<Part> parts(static_cast<std::size_t>(threads));
#pragma omp parallel for if (parallel) schedule(static) num_threads(threads)
  for (std::int64_t c = 0; c < nc; ++c) {
    Part& part = parts[std::size_t(omp_get_thread_num())];
    const Tet& t = mesh.tets[std::size_t(c)];
    const auto dt = distances(t);
    if (!crossesPlane(dt)) {
      const bool above = std::any_of(dt.begin(), dt.end(), [](double x) { return x > 0; });
      (above ? part.above : part.below).push_back(t);
      continue;
    }
    ++part.cut;
    const ClipPieces pieces = clipTet(t, dt, cutId);
    const glm::dvec3 tp[4] = {vs.at(t[0]), vs.at(t[1]), vs.at(t[2]), vs.at(t[3])};
    const double parent = volume6(tp[0], tp[1], tp[2], tp[3]);
    const double parentShape = shape(tp, parent);
    auto keep = [&](ClipTet p, std::vector<Tet>& side) {
      const glm::dvec3 pp[4] = {vs.at(p[0]), vs.at(p[1]), vs.at(p[2]), vs.at(p[3])};
      const double v = volume6(pp[0], pp[1], pp[2], pp[3]);
      if (v * parent < 0) std::swap(p[2], p[3]);  // the parent's orientation
      if (parentShape > 0) {
        const double ratio = shape(pp, v) / parentShape;
        part.minShape = std::min(part.minShape, ratio);
        if (ratio < SplitResult::kSliverRatio) ++part.slivers;
      }
      side.push_back(p);
    };
    for (int k = 0; k < pieces.belowCount; ++k) keep(pieces.below[std::size_t(k)], part.below);
    for (int k = 0; k < pieces.aboveCount; ++k) keep(pieces.above[std::size_t(k)], part.above);
  }

  SplitResult r;
  std::vector<std::vector<Tet>> belowParts, aboveParts;
  for (Part& p : parts) {
    belowParts.push_back(std::move(p.below));
    aboveParts.push_back(std::move(p.above));
    r.cutCells += p.cut;
    r.slivers += p.slivers;
    r.minShapeRatio = std::min(r.minShapeRatio, p.minShape);
  }
  r.newVertices = edges.size();
  r.snappedVertices = snapped;
  r.below = compact(vs, concat(belowParts));
  r.above = compact(vs, concat(aboveParts));
  return r;
}

}  // namespace ptvr::bricks
