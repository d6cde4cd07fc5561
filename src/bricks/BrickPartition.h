#pragma once
// Bricks: a k-d partition of a mesh into disjoint axis-aligned boxes, each holding the
// part of the mesh inside it as a mesh of its own. Cells across a splitting plane are
// clipped at it exactly (bricks/PlaneSplit.h), so the bricks together hold the same field
// over the same volume, and each brick's cells are face-conforming; the faces on a brick's
// box are its boundary.
//
// Each node splits across the longest extent of its vertices' bounds, at a vertex
// coordinate near the median cell centroid (balanced bricks; no cut at all where the mesh
// has a plane of vertices there, as grids do), preferring the coordinate farthest from its
// neighbours (fewer thin slivers). A node is a brick when it fits the budget
// (bricks/BrickBudget.h), or when splitting stops reducing it (it is then over budget,
// counted in overBudget). A mesh that fits is one brick: the mesh itself, not a copy.
//
// Built level by level with OpenMP: while there are fewer nodes than threads, each split
// runs its loops in parallel; below that, the nodes split in parallel. The result does not
// depend on the thread count.
#include <cstddef>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "bricks/BrickBudget.h"
#include "core/Camera.h"
#include "core/TetMesh.h"

namespace ptvr::bricks {

struct Brick {
  std::shared_ptr<const TetMesh> mesh;  // null while it is on disk (BrickPartition::store)
  glm::dvec3 lo{0.0}, hi{0.0};          // its k-d box, world coordinates
  std::size_t cells = 0, vertices = 0;  // its mesh's counts
};

// Where the bricks of a partition live when they are not held in memory (a brick cache on
// disk, bricks/BrickCache.h): load() reads one brick's mesh. Safe to call from several
// threads at once (reader threads, bricks/BrickPrefetch.h).
class BrickStore {
public:
  virtual ~BrickStore() = default;
  // Throws Error naming the brick and the file when it cannot be read or is corrupt.
  virtual std::shared_ptr<const TetMesh> load(std::size_t brick) const = 0;
  // The bytes load() reads for it.
  virtual std::size_t bytes(std::size_t brick) const = 0;
};

// A node of the k-d tree: an inner node splits at positions[axis] == split (local
// coordinates) into child[0] (below) and child[1] (above); a leaf names its brick.
struct KdNode {
  int axis = -1;
  float split = 0;
  int child[2] = {-1, -1};
  int brick = -1;
  bool leaf() const { return brick >= 0; }
};

struct PartitionStats {
  std::size_t sourceCells = 0, sourceVertices = 0;
  std::size_t cells = 0, vertices = 0;  // over all bricks
  std::size_t cutCells = 0;             // cells clipped at some plane (counted per cut)
  std::size_t newVertices = 0;          // vertices made on cut edges
  std::size_t snappedVertices = 0;      // vertices near a plane counted as on it
  std::size_t slivers = 0;              // pieces under SplitResult::kSliverRatio of their cell's shape
  double minShapeRatio = 1;             // smallest shape(piece) / shape(cell) (PlaneSplit.h)
  std::size_t overBudget = 0;           // bricks that could not be split to the budget
  double seconds = 0;
  std::size_t cellsAdded() const { return cells - sourceCells; }
};

struct PartitionOptions {
  bool progress = false;  // a progress line on stderr (core/ProgressMeter.h)
  int threads = 0;        // 0: OpenMP's default
};

class BrickPartition {
public:
  std::vector<Brick> bricks;
  std::vector<KdNode> nodes;  // nodes[0] is the root
  glm::dvec3 origin{0.0};     // the source mesh's origin (nodes' splits are relative to it)
  PartitionStats stats;
  std::shared_ptr<const BrickStore> store;  // null: every brick holds its mesh

  // Brick `b`'s mesh: the one it holds, or the store's (read now).
  std::shared_ptr<const TetMesh> mesh(std::size_t b) const { return bricks[b].mesh ? bricks[b].mesh : store->load(b); }

  // Brick indices in back-to-front order for `camera`: exact for disjoint boxes. At each
  // node, the child on the far side of the plane from the eye (perspective) or along the
  // view direction (parallel) comes first.
  std::vector<std::size_t> backToFront(const Camera& camera) const;
};

BrickPartition partitionMesh(std::shared_ptr<const TetMesh> mesh, const Budget& budget,
                             const PartitionOptions& options = {});

}  // namespace ptvr::bricks
