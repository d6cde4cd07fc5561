#pragma once
// TetMesh: an unstructured tetrahedral mesh with per-vertex scalars, as a structure of
// arrays. Positions are stored as float offsets from a double origin, so a mesh far
// from the world origin (e.g. translated by 1e7) keeps float precision in its local
// coordinates; world positions are origin + offset, in double.
//
// Face convention used everywhere in ptvr: face f of tetrahedron (v0, v1, v2, v3) is
// the triangle of the three vertices other than v_f ("the face opposite vertex f").
//
// Derived data (adjacency, boundary faces, bounds, ranges, volumes) is computed on
// first use and cached. The cache is not synchronised: do the first call of each
// accessor from one thread (e.g. before an OpenMP region).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/Bounds.h"

namespace ptvr {

using Tet = std::array<std::uint32_t, 4>;

// Whether a cell names one vertex twice (zero volume by construction; e.g. SPX's cell 1):
// such cells take no part in the adjacency, the gradients or the boundary.
inline bool repeatsVertex(const Tet& t) {
  return t[0] == t[1] || t[0] == t[2] || t[0] == t[3] || t[1] == t[2] || t[1] == t[3] || t[2] == t[3];
}

// Neighbour of a cell across one face; kBoundary when the face lies on the boundary.
inline constexpr std::int32_t kBoundary = -1;

struct PointArray {
  std::string name;
  std::vector<float> values;  // one per vertex
  // Bumped by whoever replaces `values` in place (time-series playback), so that what is
  // keyed on (mesh, array) — uploads, per-cell ranges, gradients — sees the change.
  std::uint64_t revision = 0;
};

struct ScalarRange {
  float lo = 0.f, hi = 0.f;
  bool constant() const { return lo == hi; }
};

// Index of the array called `name` among `names` (empty: the first); throws Error naming
// `source` and listing the names when there is none. TetMesh::arrayIndex and
// MeshSummary::arrayIndex (core/MeshSummary.h) both ask it.
std::size_t findArray(const std::vector<std::string>& names, const std::string& name, const std::string& source);

struct BoundaryFace {
  std::uint32_t cell;
  std::uint8_t face;  // 0..3, opposite vertex
};

// What `ptvr info` and the readers report about a mesh's quirks.
struct MeshQuality {
  std::size_t positive = 0, negative = 0, degenerate = 0;  // by signed volume
  std::size_t repeatedVertexCells = 0;  // a vertex index used twice in one cell
  std::size_t nonManifoldFaces = 0;     // faces shared by more than two cells
  std::size_t unusedVertices = 0;
  double minVolume = 0, maxVolume = 0, meanAbsVolume = 0;
};

class TetMesh {
public:
  TetMesh() = default;

  // --- primary data -------------------------------------------------------------
  glm::dvec3 origin{0.0};
  std::vector<glm::vec3> positions;  // offsets from origin
  std::vector<Tet> tets;
  std::vector<PointArray> arrays;
  // Time values the source file offers (Exodus, series); the arrays hold one step.
  std::vector<double> times;
  std::string sourcePath;  // for messages
  // Notes the reader wants to pass on (cells split, seam merged, ...), for `info`.
  std::vector<std::string> readerNotes;

  std::size_t vertexCount() const { return positions.size(); }
  std::size_t cellCount() const { return tets.size(); }
  glm::dvec3 worldPosition(std::uint32_t v) const {
    return origin + glm::dvec3(positions[v]);
  }

  // Sets positions from world coordinates, choosing the origin at the bounds centre.
  void setWorldPositions(const std::vector<glm::dvec3>& world);
  // The same from `count` packed x,y,z triples (NumPy arrays, for Python), read once.
  void setWorldPositions(const double* xyz, std::size_t count);
  void setWorldPositions(const float* xyz, std::size_t count);

  // Index of the array called `name`; throws Error listing the available names.
  // An empty name selects the first array (throws if there is none).
  std::size_t arrayIndex(const std::string& name) const;

  // Checks indices, counts and finiteness; throws Error naming the first bad cell or
  // vertex. Readers call it before returning.
  void validate() const;

  // --- derived on demand --------------------------------------------------------
  // neighbors()[c][f] = cell across face f of cell c, or kBoundary.
  const std::vector<std::array<std::int32_t, 4>>& neighbors() const;
  const std::vector<BoundaryFace>& boundaryFaces() const;
  const Bounds& bounds() const;  // world coordinates
  ScalarRange range(std::size_t array) const;
  const std::vector<double>& signedVolumes() const;  // world units³, (v1-v0)·((v2-v0)×(v3-v0))/6
  const MeshQuality& quality() const;
  // True when the boundary is one closed surface, convex at every boundary edge (with a
  // tolerance of 1e-6 of the bounds radius). O(F log F) in boundary faces.
  bool boundaryConvex() const;
  // Per-vertex gradients of arrays[array] (core/VertexGradients.h), computed on first
  // use and cached until the array's revision changes or invalidate().
  const std::vector<glm::vec3>& vertexGradients(std::size_t array) const;

  // Takes `neighbors` as this mesh's adjacency instead of building it (a brick cache
  // stored it, bricks/BrickCache.h): neighbors()[c][f] as TetMesh builds it, with
  // `nonManifoldFaces` faces shared by more than two cells. The boundary follows from it.
  // Throws Error when the count is not one entry per cell.
  void adoptAdjacency(std::vector<std::array<std::int32_t, 4>> neighbors, std::size_t nonManifoldFaces);
  std::size_t nonManifoldFaces() const;  // builds the adjacency when needed

  // Drops every cached derived quantity (call after editing the primary data).
  void invalidate();

  // Bytes held on the host now: the primary data's capacity plus every derived
  // quantity computed so far (adjacency, boundary, volumes, gradients).
  std::size_t hostBytes() const;

  // An id unique to this object and this state of its geometry and cells: every mesh
  // object gets a new one (copies and moves included) and invalidate() issues another.
  // Renderers key what they uploaded on it, not on the object's address (a new mesh can
  // reuse a freed one's address). Scalar changes are tracked by PointArray::revision.
  std::uint64_t id() const { return identity_.value; }

private:
  struct Identity {
    static std::uint64_t next();
    std::uint64_t value = next();
    Identity() = default;
    Identity(const Identity&) : value(next()) {}
    Identity& operator=(const Identity&) {
      value = next();
      return *this;
    }
  };
  Identity identity_;

  void buildAdjacency() const;
  bool computeBoundaryConvex() const;

  mutable std::optional<std::vector<std::array<std::int32_t, 4>>> neighbors_;
  mutable std::optional<std::vector<BoundaryFace>> boundary_;
  mutable std::optional<Bounds> bounds_;
  mutable std::optional<std::vector<double>> volumes_;
  mutable std::optional<MeshQuality> quality_;
  mutable std::optional<bool> convex_;
  mutable std::size_t nonManifold_ = 0;
  struct GradientCache {
    std::size_t array = 0;
    std::uint64_t revision = 0;
    std::vector<glm::vec3> gradients;
  };
  mutable std::vector<GradientCache> gradients_;
};

// The three vertex slots of face f, ordered so that the face normal computed as
// (b-a)×(c-a) points away from vertex f when the tet has positive volume.
inline std::array<int, 3> faceSlots(int f) {
  static constexpr int kSlots[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  return {kSlots[f][0], kSlots[f][1], kSlots[f][2]};
}

}  // namespace ptvr
