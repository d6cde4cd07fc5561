#include "mpi/RankRegions.h"

#include <algorithm>
#include <map>

#include "core/Error.h"

namespace ptvr::mpi {

namespace {

void leavesUnder(const bricks::BrickPartition& p, int node, std::vector<std::size_t>& out) {
  const bricks::KdNode& n = p.nodes[std::size_t(node)];
  if (n.leaf()) {
    out.push_back(std::size_t(n.brick));
    return;
  }
  leavesUnder(p, n.child[0], out);
  leavesUnder(p, n.child[1], out);
}

std::size_t cellsUnder(const bricks::BrickPartition& p, int node) {
  std::vector<std::size_t> leaves;
  leavesUnder(p, node, leaves);
  std::size_t cells = 0;
  for (std::size_t b : leaves) cells += p.bricks[b].cells;
  return cells;
}

// Reads the bricks of one rank through the whole partition's store.
class SubsetStore : public bricks::BrickStore {
public:
  SubsetStore(std::shared_ptr<const bricks::BrickStore> whole, std::vector<std::size_t> bricks)
      : whole_(std::move(whole)), bricks_(std::move(bricks)) {}
  std::shared_ptr<const TetMesh> load(std::size_t brick) const override { return whole_->load(bricks_.at(brick)); }
  std::size_t bytes(std::size_t brick) const override { return whole_->bytes(bricks_.at(brick)); }

private:
  std::shared_ptr<const bricks::BrickStore> whole_;
  std::vector<std::size_t> bricks_;
};

}  // namespace

RankRegions assignRanks(const bricks::BrickPartition& p, int ranks) {
  if (ranks < 1) throw Error("assignRanks: " + std::to_string(ranks) + " ranks");
  if (p.nodes.empty()) throw Error("assignRanks: the partition has no k-d tree");
  std::vector<int> roots{0};
  std::vector<std::size_t> cells{cellsUnder(p, 0)};
  while (int(roots.size()) < ranks) {
    // The splittable subtree with the most cells (ties: the lowest node, for determinism).
    int best = -1;
    for (std::size_t i = 0; i < roots.size(); ++i)
      if (!p.nodes[std::size_t(roots[i])].leaf() && (best < 0 || cells[i] > cells[std::size_t(best)]))
        best = int(i);
    if (best < 0) break;  // every subtree is one brick
    const bricks::KdNode& n = p.nodes[std::size_t(roots[std::size_t(best)])];
    roots[std::size_t(best)] = n.child[0];
    cells[std::size_t(best)] = cellsUnder(p, n.child[0]);
    roots.insert(roots.begin() + best + 1, n.child[1]);
    cells.insert(cells.begin() + best + 1, cellsUnder(p, n.child[1]));
  }
  RankRegions r;
  r.root.assign(std::size_t(ranks), -1);
  r.bricks.resize(std::size_t(ranks));
  r.cells.assign(std::size_t(ranks), 0);
  for (std::size_t i = 0; i < roots.size(); ++i) {
    r.root[i] = roots[i];
    leavesUnder(p, roots[i], r.bricks[i]);
    r.cells[i] = cells[i];
  }
  return r;
}

std::vector<int> rankOrder(const bricks::BrickPartition& p, const RankRegions& regions, const Camera& camera) {
  std::vector<int> rankOf(p.bricks.size(), -1);
  for (std::size_t rank = 0; rank < regions.bricks.size(); ++rank)
    for (std::size_t b : regions.bricks[rank]) rankOf[b] = int(rank);
  std::vector<std::size_t> order = p.backToFront(camera);
  std::reverse(order.begin(), order.end());
  std::vector<int> ranks;
  std::vector<char> seen(regions.bricks.size(), 0);
  for (std::size_t b : order) {
    const int rank = rankOf[b];
    if (rank >= 0 && !seen[std::size_t(rank)]) {
      seen[std::size_t(rank)] = 1;
      ranks.push_back(rank);
    }
  }
  for (std::size_t rank = 0; rank < seen.size(); ++rank)
    if (!seen[rank]) ranks.push_back(int(rank));
  return ranks;
}

std::shared_ptr<const bricks::BrickPartition> subPartition(const bricks::BrickPartition& p, const RankRegions& regions,
                                                           int rank) {
  auto sub = std::make_shared<bricks::BrickPartition>();
  sub->origin = p.origin;
  sub->stats = p.stats;
  const int root = regions.root.at(std::size_t(rank));
  if (root < 0) return sub;  // nothing to draw
  std::map<std::size_t, std::size_t> local;  // whole partition's brick -> this one's
  const std::vector<std::size_t>& mine = regions.bricks[std::size_t(rank)];
  for (std::size_t i = 0; i < mine.size(); ++i) {
    local[mine[i]] = i;
    bricks::Brick b = p.bricks[mine[i]];
    sub->bricks.push_back(std::move(b));
  }
  // The subtree, renumbered depth first from its root (node 0).
  std::vector<std::pair<int, int>> stack{{root, -1}};  // (node in p, parent slot in sub)
  while (!stack.empty()) {
    const auto [node, parentSlot] = stack.back();
    stack.pop_back();
    const int at = int(sub->nodes.size());
    if (parentSlot >= 0) sub->nodes[std::size_t(parentSlot / 2)].child[parentSlot % 2] = at;
    bricks::KdNode n = p.nodes[std::size_t(node)];
    if (n.leaf()) {
      n.brick = int(local.at(std::size_t(n.brick)));
      sub->nodes.push_back(n);
      continue;
    }
    const int c0 = n.child[0], c1 = n.child[1];
    n.child[0] = n.child[1] = -1;
    sub->nodes.push_back(n);
    stack.push_back({c1, at * 2 + 1});
    stack.push_back({c0, at * 2 + 0});
  }
  if (p.store) sub->store = std::make_shared<SubsetStore>(p.store, mine);
  return sub;
}

std::shared_ptr<const bricks::BrickPartition> treeOf(const bricks::BrickPartition& p) {
  auto tree = std::make_shared<bricks::BrickPartition>();
  tree->nodes = p.nodes;
  tree->origin = p.origin;
  tree->stats = p.stats;
  for (const bricks::Brick& b : p.bricks) tree->bricks.push_back({nullptr, b.lo, b.hi, b.cells, b.vertices});
  return tree;
}

}  // namespace ptvr::mpi
