#include "core/TetMesh.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <sstream>

#include <glm/geometric.hpp>

#include "core/Error.h"
#include "core/VertexGradients.h"

namespace ptvr {

namespace {

// The origin is the bounds centre (in double); positions are float offsets from it.
template <class T>
void setWorld(const T* xyz, std::size_t count, glm::dvec3& origin, std::vector<glm::vec3>& positions) {
  auto at = [xyz](std::size_t i) { return glm::dvec3(double(xyz[3 * i]), double(xyz[3 * i + 1]), double(xyz[3 * i + 2])); };
  Bounds b;
  for (std::size_t i = 0; i < count; ++i) b.extend(at(i));
  origin = b.empty() ? glm::dvec3(0.0) : b.center();
  positions.resize(count);
  for (std::size_t i = 0; i < count; ++i) positions[i] = glm::vec3(at(i) - origin);
}

}  // namespace

void TetMesh::setWorldPositions(const std::vector<glm::dvec3>& world) {
  static_assert(sizeof(glm::dvec3) == 3 * sizeof(double));
  setWorldPositions(world.empty() ? nullptr : &world[0].x, world.size());
}

void TetMesh::setWorldPositions(const double* xyz, std::size_t count) {
  setWorld(xyz, count, origin, positions);
  invalidate();
}

void TetMesh::setWorldPositions(const float* xyz, std::size_t count) {
  setWorld(xyz, count, origin, positions);
  invalidate();
}

std::size_t findArray(const std::vector<std::string>& names, const std::string& name, const std::string& source) {
  if (name.empty()) {
    if (names.empty()) throw Error("TetMesh: " + source + " has no point scalar array to render");
    return 0;
  }
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw Error("--array: " + source + " has no point array '" + name + "'; it has: " + (list.empty() ? "(none)" : list));
}

std::size_t TetMesh::arrayIndex(const std::string& name) const {
  std::vector<std::string> names;
  for (const auto& a : arrays) names.push_back(a.name);
  return findArray(names, name, sourcePath);
}

void TetMesh::validate() const {
  const std::string where = "TetMesh: " + (sourcePath.empty() ? "<memory>" : sourcePath);
  const std::size_t nv = positions.size();
  if (!std::isfinite(origin.x) || !std::isfinite(origin.y) || !std::isfinite(origin.z))
    throw Error(where + ": the mesh origin is not finite");
  for (std::size_t v = 0; v < nv; ++v) {
    const auto& p = positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      std::ostringstream os;
      os << where << ": vertex " << v << " has a non-finite coordinate (" << p.x << ", "
         << p.y << ", " << p.z << ")";
      throw Error(os.str());
    }
  }
  for (std::size_t c = 0; c < tets.size(); ++c)
    for (int k = 0; k < 4; ++k)
      if (tets[c][k] >= nv) {
        std::ostringstream os;
        os << where << ": cell " << c << " has vertex " << tets[c][k] << ", but the mesh has "
           << nv << " vertices";
        throw Error(os.str());
      }
  for (const auto& a : arrays) {
    if (a.values.size() != nv) {
      std::ostringstream os;
      os << where << ": point array '" << a.name << "' has " << a.values.size()
         << " values, but the mesh has " << nv << " vertices";
      throw Error(os.str());
    }
    for (std::size_t v = 0; v < nv; ++v)
      if (!std::isfinite(a.values[v])) {
        std::ostringstream os;
        os << where << ": point array '" << a.name << "' is not finite at vertex " << v
           << " (" << a.values[v] << ")";
        throw Error(os.str());
      }
  }
}

std::uint64_t TetMesh::Identity::next() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

void TetMesh::invalidate() {
  identity_.value = Identity::next();
  neighbors_.reset();
  boundary_.reset();
  bounds_.reset();
  volumes_.reset();
  quality_.reset();
  convex_.reset();
  nonManifold_ = 0;
  gradients_.clear();
}

const std::vector<glm::vec3>& TetMesh::vertexGradients(std::size_t array) const {
  if (array >= arrays.size())
    throw Error("TetMesh::vertexGradients: " + sourcePath + ": no array " + std::to_string(array));
  for (auto& g : gradients_)
    if (g.array == array) {
      if (g.revision != arrays[array].revision || g.gradients.size() != positions.size()) {
        g.gradients = computeVertexGradients(*this, arrays[array].values);
        g.revision = arrays[array].revision;
      }
      return g.gradients;
    }
  gradients_.push_back({array, arrays[array].revision,
                        computeVertexGradients(*this, arrays[array].values)});
  return gradients_.back().gradients;
}

namespace {

// A face under its smallest vertex: the other two (sorted) and whose face it is.
struct FaceEntry {
  std::uint32_t v1, v2, cell;
  std::uint8_t face;
};

}  // namespace

// Every face, bucketed by its smallest vertex (a counting sort), each bucket sorted by
// (middle vertex, largest vertex, cell, face): the order of one sort of all 4n faces by
// (sorted vertex triple, cell, face), so equal neighbours are the two sides of an
// interior face. O(n) plus small sorts, the buckets in parallel; no hash tables,
// deterministic. A cell that repeats a vertex (zero volume by construction, e.g. SPX's
// cell 1) takes no part: two of its faces are the same triangle and would pair with each
// other or make a real face look non-manifold. Its neighbours are all kBoundary and none
// of its faces is listed as a boundary face; quality() counts it.
void TetMesh::buildAdjacency() const {
  const std::size_t n = tets.size();
  std::uint32_t maxId = 0;
  for (const auto& t : tets) maxId = std::max({maxId, t[0], t[1], t[2], t[3]});
  const std::size_t buckets = n == 0 ? 0 : std::size_t(maxId) + 1;
  auto sorted = [](const Tet& t, int f) {
    const auto s = faceSlots(f);
    std::uint32_t a = t[std::size_t(s[0])], b = t[std::size_t(s[1])], c = t[std::size_t(s[2])];
    if (a > b) std::swap(a, b);
    if (b > c) std::swap(b, c);
    if (a > b) std::swap(a, b);
    return std::array<std::uint32_t, 3>{a, b, c};
  };
  std::vector<std::size_t> start(buckets + 1, 0);
  for (const auto& t : tets)
    if (!repeatsVertex(t))
      for (int f = 0; f < 4; ++f) ++start[sorted(t, f)[0] + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<FaceEntry> faces(buckets ? start[buckets] : 0);
  {
    std::vector<std::size_t> next(start.begin(), start.end() - (buckets ? 1 : 0));
    for (std::size_t c = 0; c < n; ++c) {
      if (repeatsVertex(tets[c])) continue;
      for (int f = 0; f < 4; ++f) {
        const auto v = sorted(tets[c], f);
        faces[next[v[0]]++] = {v[1], v[2], static_cast<std::uint32_t>(c), static_cast<std::uint8_t>(f)};
      }
    }
  }
  std::vector<std::array<std::int32_t, 4>> nb(n, {kBoundary, kBoundary, kBoundary, kBoundary});
  std::vector<BoundaryFace> boundary;
  std::size_t nonManifold = 0;
#pragma omp parallel
  {
    std::vector<BoundaryFace> mine;
    std::size_t mineNonManifold = 0;
#pragma omp for schedule(dynamic, 1024) nowait
    for (std::int64_t bucket = 0; bucket < std::int64_t(buckets); ++bucket) {
      const auto first = faces.begin() + std::ptrdiff_t(start[std::size_t(bucket)]);
      const auto last = faces.begin() + std::ptrdiff_t(start[std::size_t(bucket) + 1]);
      std::sort(first, last, [](const FaceEntry& a, const FaceEntry& b) {
        if (a.v1 != b.v1) return a.v1 < b.v1;
        if (a.v2 != b.v2) return a.v2 < b.v2;
        return a.cell != b.cell ? a.cell < b.cell : a.face < b.face;
      });
      for (auto i = first; i != last;) {
        auto j = i + 1;
        while (j != last && j->v1 == i->v1 && j->v2 == i->v2) ++j;
        const auto count = j - i;
        if (count == 2) {
          nb[i->cell][i->face] = static_cast<std::int32_t>((i + 1)->cell);
          nb[(i + 1)->cell][(i + 1)->face] = static_cast<std::int32_t>(i->cell);
        } else if (count == 1) {
          mine.push_back({i->cell, i->face});
        } else {
          // More than two cells on one face: the mesh is not a manifold there. Leave the
          // face as boundary on every cell so walks stop instead of jumping arbitrarily.
          ++mineNonManifold;
          for (auto k = i; k != j; ++k) mine.push_back({k->cell, k->face});
        }
        i = j;
      }
    }
#pragma omp critical(ptvr_adjacency)
    {
      boundary.insert(boundary.end(), mine.begin(), mine.end());
      nonManifold += mineNonManifold;
    }
  }
  std::sort(boundary.begin(), boundary.end(), [](const BoundaryFace& a, const BoundaryFace& b) {
    return a.cell != b.cell ? a.cell < b.cell : a.face < b.face;
  });
  neighbors_ = std::move(nb);
  boundary_ = std::move(boundary);
  nonManifold_ = nonManifold;
}

const std::vector<std::array<std::int32_t, 4>>& TetMesh::neighbors() const {
  if (!neighbors_) buildAdjacency();
  return *neighbors_;
}

void TetMesh::adoptAdjacency(std::vector<std::array<std::int32_t, 4>> neighbors, std::size_t nonManifoldFaces) {
  if (neighbors.size() != tets.size())
    throw Error("TetMesh: " + sourcePath + ": an adjacency of " + std::to_string(neighbors.size()) +
                " cells for " + std::to_string(tets.size()) + " cells");
  // The boundary as buildAdjacency lists it: every face without a neighbour, of the cells
  // that take part (no repeated vertex), by cell then face.
  std::vector<BoundaryFace> boundary;
  for (std::size_t c = 0; c < tets.size(); ++c) {
    if (repeatsVertex(tets[c])) continue;
    for (int f = 0; f < 4; ++f)
      if (neighbors[c][std::size_t(f)] == kBoundary)
        boundary.push_back({static_cast<std::uint32_t>(c), static_cast<std::uint8_t>(f)});
  }
  neighbors_ = std::move(neighbors);
  boundary_ = std::move(boundary);
  nonManifold_ = nonManifoldFaces;
}

std::size_t TetMesh::nonManifoldFaces() const {
  if (!neighbors_) buildAdjacency();
  return nonManifold_;
}

const std::vector<BoundaryFace>& TetMesh::boundaryFaces() const {
  if (!boundary_) buildAdjacency();
  return *boundary_;
}

const Bounds& TetMesh::bounds() const {
  if (!bounds_) {
    Bounds b;
    for (std::size_t v = 0; v < positions.size(); ++v)
      b.extend(worldPosition(static_cast<std::uint32_t>(v)));
    bounds_ = b;
  }
  return *bounds_;
}

ScalarRange TetMesh::range(std::size_t array) const {
  if (array >= arrays.size()) throw Error("TetMesh::range: no array " + std::to_string(array));
  const auto& v = arrays[array].values;
  if (v.empty()) return {};
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return {*lo, *hi};
}

const std::vector<double>& TetMesh::signedVolumes() const {
  if (!volumes_) {
    std::vector<double> vol(tets.size());
    for (std::size_t c = 0; c < tets.size(); ++c) {
      // Local (offset) coordinates in double: the origin cancels in the differences.
      const glm::dvec3 p0(positions[tets[c][0]]);
      const glm::dvec3 a = glm::dvec3(positions[tets[c][1]]) - p0;
      const glm::dvec3 b = glm::dvec3(positions[tets[c][2]]) - p0;
      const glm::dvec3 d = glm::dvec3(positions[tets[c][3]]) - p0;
      vol[c] = glm::dot(a, glm::cross(b, d)) / 6.0;
    }
    volumes_ = std::move(vol);
  }
  return *volumes_;
}

const MeshQuality& TetMesh::quality() const {
  if (!quality_) {
    MeshQuality q;
    const auto& vol = signedVolumes();
    double sumAbs = 0;
    for (double v : vol) sumAbs += std::abs(v);
    q.meanAbsVolume = vol.empty() ? 0 : sumAbs / double(vol.size());
    // "Degenerate" = volume below 1e-9 of the mean cell volume (round-off of a flat cell).
    const double eps = 1e-9 * q.meanAbsVolume;
    q.minVolume = vol.empty() ? 0 : *std::min_element(vol.begin(), vol.end());
    q.maxVolume = vol.empty() ? 0 : *std::max_element(vol.begin(), vol.end());
    std::vector<char> used(positions.size(), 0);
    for (std::size_t c = 0; c < tets.size(); ++c) {
      const auto& t = tets[c];
      for (auto v : t) used[v] = 1;
      const bool repeated = repeatsVertex(t);
      if (repeated) ++q.repeatedVertexCells;
      if (repeated || std::abs(vol[c]) <= eps)
        ++q.degenerate;
      else if (vol[c] > 0)
        ++q.positive;
      else
        ++q.negative;
    }
    q.unusedVertices = std::size_t(std::count(used.begin(), used.end(), 0));
    boundaryFaces();
    q.nonManifoldFaces = nonManifold_;
    quality_ = q;
  }
  return *quality_;
}

// A closed, connected boundary surface that is locally convex at every edge bounds a
// convex body, so it suffices to check each boundary edge's dihedral angle (the far
// vertex of one face must not lie in front of the other face's plane) and that the
// boundary is one connected, edge-manifold surface. O(F log F) in boundary faces.
bool TetMesh::boundaryConvex() const {
  if (!convex_) convex_ = computeBoundaryConvex();
  return *convex_;
}

bool TetMesh::computeBoundaryConvex() const {
  const auto& bf = boundaryFaces();
  const auto& vol = signedVolumes();
  if (bf.empty()) return !tets.empty();
  struct EdgeUse {
    std::uint32_t a, b;  // sorted vertex ids
    std::uint32_t face;  // index into bf
    std::uint32_t far;   // the face's third vertex
  };
  std::vector<EdgeUse> edges;
  edges.reserve(3 * bf.size());
  for (std::size_t i = 0; i < bf.size(); ++i) {
    const auto& t = tets[bf[i].cell];
    const auto s = faceSlots(bf[i].face);
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = t[s[k]], b = t[s[(k + 1) % 3]];
      if (a > b) std::swap(a, b);
      edges.push_back({a, b, static_cast<std::uint32_t>(i), t[s[(k + 2) % 3]]});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return x.a != y.a ? x.a < y.a : (x.b != y.b ? x.b < y.b : x.face < y.face);
  });

  // Outward unit normal of boundary face i (zero for a degenerate face).
  auto outward = [&](std::uint32_t i, glm::dvec3& p0) {
    const auto& t = tets[bf[i].cell];
    const auto s = faceSlots(bf[i].face);
    p0 = glm::dvec3(positions[t[s[0]]]);
    glm::dvec3 n = glm::cross(glm::dvec3(positions[t[s[1]]]) - p0,
                              glm::dvec3(positions[t[s[2]]]) - p0);
    const double len = glm::length(n);
    if (len == 0 || vol[bf[i].cell] == 0) return glm::dvec3(0.0);
    n /= len;
    return vol[bf[i].cell] < 0 ? -n : n;  // an inverted cell's slots wind inward
  };

  std::vector<std::uint32_t> parent(bf.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  const double tol = 1e-6 * bounds().radius();
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].a == edges[i].a && edges[j].b == edges[i].b) ++j;
    if (j - i != 2) return false;  // an open or non-manifold boundary edge
    const EdgeUse& e0 = edges[i];
    const EdgeUse& e1 = edges[i + 1];
    parent[find(e0.face)] = find(e1.face);
    for (const auto& [face, other] : {std::pair{e0.face, e1.far}, std::pair{e1.face, e0.far}}) {
      glm::dvec3 o;
      const glm::dvec3 n = outward(face, o);
      if (n != glm::dvec3(0.0) && glm::dot(glm::dvec3(positions[other]) - o, n) > tol) return false;
    }
    i = j;
  }
  const std::uint32_t root = find(0);
  for (std::uint32_t i = 1; i < bf.size(); ++i)
    if (find(i) != root) return false;  // several boundary surfaces: a cavity or pieces
  return true;
}

namespace {
template <class T>
std::size_t capacityBytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
}  // namespace

std::size_t TetMesh::hostBytes() const {
  std::size_t n = sizeof(*this) + capacityBytes(positions) + capacityBytes(tets) + capacityBytes(arrays) +
                  capacityBytes(times);
  for (const auto& a : arrays) n += capacityBytes(a.values) + a.name.capacity();
  if (neighbors_) n += capacityBytes(*neighbors_);
  if (boundary_) n += capacityBytes(*boundary_);
  if (volumes_) n += capacityBytes(*volumes_);
  for (const auto& g : gradients_) n += capacityBytes(g.gradients);
  return n;
}

}  // namespace ptvr
