#include "mpi/DistributedRender.h"

#include <mpi.h>

#include <algorithm>
#include <functional>
#include <cmath>
#include <memory>
#include <optional>

#include "bricks/BrickCache.h"
#include "bricks/BrickPartition.h"
#include "core/Clock.h"
#include "core/Error.h"
#include "mpi/RankRegions.h"
#include "mpi/Redistribute.h"
#include "mpi/Together.h"
#include "scene/BrickCacheBuild.h"
#include "scene/FrameRenderer.h"

namespace ptvr::mpi {

namespace {

// This rank's share of the mesh: its bricks, the ranks' front-to-back order for a view,
// and the whole mesh's summary.
struct Share {
  std::shared_ptr<const bricks::BrickPartition> mine;
  std::function<std::vector<int>(const Camera&)> order;
  MeshSummary summary;
  bricks::BudgetOptions budget;
  std::size_t cells = 0;  // this rank's
  std::optional<RedistributionStats> redistribution;  // from a .pvtu
};

// From one file or a brick cache: every rank has the same partition, and owns a k-d subtree
// of it (mpi/RankRegions.h).
Share shareOfPartition(const MpiSession& mpi, const scene::ViewOptions& view, const std::string& cacheDir,
                       bool progress) {
  Share share;
  share.budget = view.rendererOptions.bricks;
  std::shared_ptr<const bricks::BrickPartition> whole;
  std::shared_ptr<const bricks::BrickCache> cache;
  if (!cacheDir.empty()) {
    // Rank 0 makes sure the cache is there and current (checking every brick); then every
    // rank opens it, and the others check the bricks they will read, below.
    together(mpi, [&] {
      if (mpi.rank() == 0) (void)scene::openBrickCache(view, cacheDir, progress);
    });
    bricks::BrickCache::Opened opened;
    together(mpi, [&] {
      opened = bricks::BrickCache::open(cacheDir, scene::brickCacheKey(view.mesh, share.budget), view.mesh.array, 0,
                                        false);
      if (!opened.cache) throw Error("--brick-cache " + cacheDir + ": " + opened.whyNot);
    });
    cache = opened.cache;
    share.summary = opened.cache->summary();
    share.budget = opened.cache->budget();
    whole = opened.partition;
  } else {
    // Every rank reads the file and cuts it the same way (the partition does not depend
    // on the thread count), then keeps only its own bricks.
    together(mpi, [&] {
      auto mesh = std::make_shared<const TetMesh>(scene::loadMesh(view.mesh, scene::ArraysNeeded::Mapped));
      share.summary = summarize(*mesh);
      if (!share.budget.given()) share.budget = defaultBudget(mesh->cellCount(), mpi.size());
      whole = std::make_shared<const bricks::BrickPartition>(
          bricks::partitionMesh(std::move(mesh), bricks::makeBudget(share.budget), {progress && mpi.rank() == 0, 0}));
    });
  }
  // Every rank must have cut the same bricks, or their shares would not agree.
  together(mpi, [&] { requireSamePartition(mpi, *whole); });
  auto regions = std::make_shared<const RankRegions>(assignRanks(*whole, mpi.size()));
  if (cache)  // every rank takes part (a collective); rank 0 checked them all already
    together(mpi, [&] {
      if (mpi.rank() == 0) return;
      if (std::string why = cache->checkBricks(regions->bricks[std::size_t(mpi.rank())]); !why.empty())
        throw Error("--brick-cache " + cacheDir + ": " + why);
    });
  share.mine = subPartition(*whole, *regions, mpi.rank());
  share.cells = regions->cells[std::size_t(mpi.rank())];
  // The order needs only the tree: the bricks' meshes (of the other ranks) go.
  std::shared_ptr<const bricks::BrickPartition> tree = treeOf(*whole);
  share.order = [tree, regions](const Camera& c) { return rankOrder(*tree, *regions, c); };
  return share;
}

// From a .pvtu: each rank reads its pieces, and the ranks redistribute the cells into one
// k-d box each (mpi/Redistribute.h); each rank then cuts its box into bricks.
Share shareOfPieces(const MpiSession& mpi, const scene::ViewOptions& view, bool progress) {
  Share share;
  ReadOptions ro;
  ro.format = view.mesh.format;
  ro.sanitize = view.mesh.sanitize;
  if (!view.mesh.array.empty()) ro.arrays = {view.mesh.array};
  ro.firstArrayOnly = view.mesh.array.empty();
  auto r = std::make_shared<Redistributed>(redistributePvtu(mpi, view.mesh.path, ro));
  share.summary = r->summary;
  share.redistribution = r->stats;
  share.budget = view.rendererOptions.bricks.given() ? view.rendererOptions.bricks
                                                     : defaultBudget(r->summary.cells, mpi.size());
  share.cells = r->mesh.cellCount();
  together(mpi, [&] {
    if (r->mesh.cellCount() == 0) {
      share.mine = std::make_shared<bricks::BrickPartition>();
      return;
    }
    auto mesh = std::make_shared<const TetMesh>(std::move(r->mesh));
    share.mine = std::make_shared<const bricks::BrickPartition>(
        bricks::partitionMesh(std::move(mesh), bricks::makeBudget(share.budget), {progress && mpi.rank() == 0, 0}));
  });
  auto tree = std::make_shared<const bricks::BrickPartition>(std::move(r->ranks));
  share.order = [tree](const Camera& c) {
    std::vector<std::size_t> order = tree->backToFront(c);  // bricks are the ranks
    std::vector<int> ranks(order.rbegin(), order.rend());
    return ranks;
  };
  return share;
}

bool isPvtu(const std::string& path) {
  return path.size() > 5 && path.compare(path.size() - 5, 5, ".pvtu") == 0;
}

}  // namespace

DistributedFrame renderDistributed(const MpiSession& mpi, const scene::ViewOptions& given, const std::string& cacheDir,
                                   const std::string& compositeName, bool progress) {
  const auto t0 = Clock::now();
  DistributedFrame out;
  scene::ViewOptions view = given;
  std::optional<IceTCompositor> compositor;
  together(mpi, [&] { compositor.emplace(compositeName); });
  const Share share = cacheDir.empty() && (isPvtu(view.mesh.path) || view.mesh.format == "pvtu")
                          ? shareOfPieces(mpi, view, progress)
                          : shareOfPartition(mpi, view, cacheDir, progress);
  const double loadSeconds = secondsSince(t0);
  out.cells = share.summary.cells;

  scene::FrameRenderer renderer;
  scene::Frame frame;
  const auto t1 = Clock::now();
  together(mpi, [&] {
    if (share.mine->bricks.empty()) {
      // Nothing of the mesh here: a transparent image (the scene, for the camera).
      view.rendererOptions.bricks = share.budget;
      frame.scene = scene::makeScene(share.summary, view);
      frame.image = ImageRGBA(frame.scene.width, frame.scene.height);
      scene::ViewOptions resolved = view;
      scene::resolveRenderer(resolved);
      frame.renderer = resolved.renderer;
    } else {
      frame = renderer.render(share.summary, share.mine, share.budget, view, progress && mpi.rank() == 0);
    }
  });
  const double renderSeconds = secondsSince(t1);

  together(mpi, [&] { out.image = compositor->composite(mpi, frame.image, share.order(frame.scene.camera), out.composite); });
  out.scene = frame.scene;
  out.renderer = frame.renderer;
  out.stats = frame.stats;
  out.array = share.summary.arrays.at(frame.scene.array);
  // Every rank's share and times, for rank 0's --stats.
  const std::vector<double> bricks = mpi.gather(double(share.mine->bricks.size()));
  const std::vector<double> cells = mpi.gather(double(share.cells));
  const std::vector<double> render = mpi.gather(renderSeconds);
  const std::vector<double> load = mpi.gather(loadSeconds);
  // Every rank has a redistribution or none does (the input decides).
  std::vector<std::vector<double>> redistribution;
  if (share.redistribution)
    for (const auto field : RedistributionStats::kFields) redistribution.push_back(mpi.gather(*share.redistribution.*field));
  for (std::size_t r = 0; r < bricks.size(); ++r) {
    RankReport rr{bricks[r], cells[r], render[r], load[r], std::nullopt};
    if (share.redistribution) {
      rr.redistribution.emplace();
      for (std::size_t k = 0; k < redistribution.size(); ++k)
        (*rr.redistribution).*RedistributionStats::kFields[k] = redistribution[k][r];
    }
    out.ranks.push_back(rr);
  }
  return out;
}

}  // namespace ptvr::mpi
