#include "bricks/BrickPartition.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include <omp.h>

#include "bricks/PlaneSplit.h"
#include "core/Clock.h"
#include "core/ProgressMeter.h"

namespace ptvr::bricks {

namespace {

// Candidates each side of the median coordinate; a window this small stays within a few
// cells of the median.
constexpr std::ptrdiff_t kPlaneWindow = 16;
// A split that leaves a side with at least this share of the node's cost made no progress.
constexpr double kNoProgress = 0.99;

struct LocalBox {
  glm::vec3 lo{std::numeric_limits<float>::infinity()}, hi{-std::numeric_limits<float>::infinity()};
};

LocalBox vertexBox(const TetMesh& m) {
  LocalBox b;
  for (const glm::vec3& p : m.positions) {
    b.lo = glm::min(b.lo, p);
    b.hi = glm::max(b.hi, p);
  }
  return b;
}

// The plane a node splits at (see BrickPartition.h), or none for a flat node.
std::optional<AxisPlane> choosePlane(const TetMesh& m) {
  const LocalBox box = vertexBox(m);
  const glm::vec3 ext = box.hi - box.lo;
  const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
  if (!(ext[axis] > 0)) return std::nullopt;
  std::vector<float> centroids(m.cellCount());
  for (std::size_t c = 0; c < m.cellCount(); ++c) {
    const Tet& t = m.tets[c];
    centroids[c] = 0.25f * (m.positions[t[0]][axis] + m.positions[t[1]][axis] +
                            m.positions[t[2]][axis] + m.positions[t[3]][axis]);
  }
  auto mid = centroids.begin() + std::ptrdiff_t(centroids.size() / 2);
  std::nth_element(centroids.begin(), mid, centroids.end());
  const float median = *mid;

  // The distinct vertex coordinates in a band around the median, widened until it holds
  // the window each side (or reaches the bounds): all of them in the band, so that the
  // neighbours of every coordinate but the band's first and last are its true neighbours.
  const double extent = double(ext[axis]);
  // Start as wide as the window would be were every coordinate distinct (unstructured
  // meshes); a grid's repeated coordinates need a few doublings.
  double half = extent * 2 * kPlaneWindow / double(std::max<std::size_t>(m.vertexCount(), 1));
  std::vector<float> coords;
  std::ptrdiff_t at = 0;
  for (;;) {
    coords.clear();
    for (const glm::vec3& p : m.positions)
      if (std::abs(double(p[axis]) - median) <= half) coords.push_back(p[axis]);
    std::sort(coords.begin(), coords.end());
    coords.erase(std::unique(coords.begin(), coords.end()), coords.end());
    at = std::lower_bound(coords.begin(), coords.end(), median) - coords.begin();
    const bool belowDone = at > kPlaneWindow || median - half <= box.lo[axis];
    const bool aboveDone = std::ptrdiff_t(coords.size()) - at > kPlaneWindow + 1 || median + half >= box.hi[axis];
    if ((belowDone && aboveDone) || half >= extent) break;
    half *= 2;
  }
  const auto n = std::ptrdiff_t(coords.size());
  // Interior coordinates only (1 .. n-2, and never the bounds), so that both sides keep cells.
  auto interior = [&](std::ptrdiff_t k) {
    return k >= 1 && k <= n - 2 && coords[std::size_t(k)] > box.lo[axis] && coords[std::size_t(k)] < box.hi[axis];
  };
  std::ptrdiff_t best = -1;
  double bestGap = -1, bestOff = 0;
  for (std::ptrdiff_t k = at - kPlaneWindow; k <= at + kPlaneWindow; ++k) {
    if (!interior(k)) continue;
    const std::size_t i = std::size_t(k);
    const double gap = std::min(double(coords[i]) - coords[i - 1], double(coords[i + 1]) - coords[i]);
    const double off = std::abs(double(coords[i]) - median);
    if (gap > bestGap || (gap == bestGap && off < bestOff)) best = k, bestGap = gap, bestOff = off;
  }
  if (best < 0) return AxisPlane{axis, 0.5f * (box.lo[axis] + box.hi[axis])};
  return AxisPlane{axis, coords[std::size_t(best)]};
}

struct Work {
  std::shared_ptr<const TetMesh> mesh;
  std::shared_ptr<TetMesh> made;  // mesh, when the partition made it (not the source)
  int node = 0;
  LocalBox box;  // the k-d box
};

struct Outcome {
  std::optional<SplitResult> split;  // none: the node is a brick
  AxisPlane plane;
  bool overBudget = false;
};

Outcome process(const Work& w, const Budget& budget, bool parallel) {
  Outcome o;
  const TetMesh& m = *w.mesh;
  if (budget.fits(m.cellCount(), m.vertexCount()) || m.cellCount() <= 1) return o;
  const auto plane = choosePlane(m);
  if (!plane) {
    o.overBudget = true;
    return o;
  }
  SplitResult r = splitAtPlane(m, *plane, parallel);
  const double cost = budget.cost(m.cellCount(), m.vertexCount());
  if (std::max(budget.cost(r.below.cellCount(), r.below.vertexCount()),
               budget.cost(r.above.cellCount(), r.above.vertexCount())) >= kNoProgress * cost) {
    o.overBudget = true;
    return o;
  }
  o.plane = *plane;
  o.split = std::move(r);
  return o;
}

}  // namespace

BrickPartition partitionMesh(std::shared_ptr<const TetMesh> mesh, const Budget& given,
                             const PartitionOptions& options) {
  const auto t0 = Clock::now();
  const Budget budget = given.forMesh(mesh->cellCount(), mesh->vertexCount());
  BrickPartition p;
  p.origin = mesh->origin;
  p.stats.sourceCells = mesh->cellCount();
  p.stats.sourceVertices = mesh->vertexCount();
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  // Progress by levels of the tree, each level's share by the cells of the nodes done:
  // the levels a halving budget needs, plus one for what clipping adds. Past them it waits
  // at 99%; the last unit is the end.
  const bool split = !budget.fits(mesh->cellCount(), mesh->vertexCount());
  const double ratio = split ? budget.cost(mesh->cellCount(), mesh->vertexCount()) / budget.limit : 1;
  const int levels = 1 + int(std::ceil(std::log2(std::max(ratio, 1.0))));
  constexpr std::uint64_t kPerLevel = 1000;
  ProgressMeter progress(options.progress && split, "bricks", kPerLevel * std::uint64_t(levels) + 1, "");

  p.nodes.emplace_back();
  std::vector<Work> level;
  level.push_back({mesh, nullptr, 0, vertexBox(*mesh)});
  const std::string source = mesh->sourcePath;
  mesh.reset();
  for (int depth = 0; !level.empty(); ++depth) {
    std::vector<Outcome> outcomes(level.size());
    const bool nodesInParallel = level.size() >= std::size_t(threads);
    double levelCells = 0;
    for (const Work& w : level) levelCells += double(w.mesh->cellCount());
#pragma omp parallel for if (nodesInParallel) schedule(dynamic, 1) num_threads(threads)
    for (std::int64_t i = 0; i < std::int64_t(level.size()); ++i) {
      const Work& w = level[std::size_t(i)];
      outcomes[std::size_t(i)] = process(w, budget, !nodesInParallel);
      if (depth < levels)
        progress.advance(std::uint64_t(double(kPerLevel) * double(w.mesh->cellCount()) / levelCells));
    }

    std::vector<Work> next;
    for (std::size_t i = 0; i < level.size(); ++i) {
      Work& w = level[i];
      Outcome& o = outcomes[i];
      if (!o.split) {
        Brick b;
        if (w.made) w.made->sourcePath = source + "#brick" + std::to_string(p.bricks.size());
        b.mesh = std::move(w.mesh);
        b.cells = b.mesh->cellCount();
        b.vertices = b.mesh->vertexCount();
        b.lo = p.origin + glm::dvec3(w.box.lo);
        b.hi = p.origin + glm::dvec3(w.box.hi);
        p.nodes[std::size_t(w.node)].brick = int(p.bricks.size());
        p.stats.overBudget += o.overBudget ? 1 : 0;
        p.bricks.push_back(std::move(b));
        continue;
      }
      SplitResult& r = *o.split;
      p.stats.cutCells += r.cutCells;
      p.stats.newVertices += r.newVertices;
      p.stats.slivers += r.slivers;
      p.stats.minShapeRatio = std::min(p.stats.minShapeRatio, r.minShapeRatio);
      p.stats.snappedVertices += r.snappedVertices;
      KdNode& node = p.nodes[std::size_t(w.node)];
      node.axis = o.plane.axis;
      node.split = o.plane.value;
      TetMesh* sides[2] = {&r.below, &r.above};
      for (int s = 0; s < 2; ++s) {
        const int child = int(p.nodes.size());
        p.nodes[std::size_t(w.node)].child[s] = child;
        p.nodes.emplace_back();
        LocalBox box = w.box;
        (s == 0 ? box.hi : box.lo)[o.plane.axis] = o.plane.value;
        auto made = std::make_shared<TetMesh>(std::move(*sides[s]));
        next.push_back({made, made, child, box});
      }
      w.mesh.reset();
      w.made.reset();
    }
    level = std::move(next);
  }
  progress.advance(kPerLevel * std::uint64_t(levels) + 1);  // clamped: the end
  for (std::size_t b = 0; b < p.bricks.size(); ++b) {
    p.stats.cells += p.bricks[b].cells;
    p.stats.vertices += p.bricks[b].vertices;
  }
  p.stats.seconds = secondsSince(t0);
  return p;
}

std::vector<std::size_t> BrickPartition::backToFront(const Camera& camera) const {
  std::vector<std::size_t> order;
  order.reserve(bricks.size());
  const glm::dvec3 eye = camera.position - origin;
  const glm::dvec3 dir = camera.focalPoint - camera.position;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const KdNode& n = nodes[std::size_t(stack.back())];
    stack.pop_back();
    if (n.leaf()) {
      order.push_back(std::size_t(n.brick));
      continue;
    }
    // far: the child the eye is not on (perspective), or the one the view looks into.
    const bool aboveIsFar = camera.parallel ? dir[n.axis] > 0 : eye[n.axis] < double(n.split);
    const int far = n.child[aboveIsFar ? 1 : 0], nearChild = n.child[aboveIsFar ? 0 : 1];
    stack.push_back(nearChild);  // popped after the far subtree is done
    stack.push_back(far);
  }
  return order;
}

}  // namespace ptvr::bricks
