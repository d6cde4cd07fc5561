#include "mpi/DistributedRender.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "bricks/BrickCache.h"
#include "bricks/BrickPartition.h"
#include "core/Clock.h"
#include "core/Error.h"
#include "mpi/RankRegions.h"
#include "mpi/Together.h"
#include "scene/BrickCacheBuild.h"
#include "scene/FrameRenderer.h"

namespace ptvr::mpi {

DistributedFrame renderDistributed(const MpiSession& mpi, const scene::ViewOptions& given, const std::string& cacheDir,
                                   const std::string& compositeName, bool progress) {
  const auto t0 = Clock::now();
  DistributedFrame out;
  scene::ViewOptions view = given;
  std::shared_ptr<const bricks::BrickPartition> whole;
  MeshSummary summary;
  bricks::BudgetOptions budget = view.rendererOptions.bricks;
  std::optional<IceTCompositor> compositor;
  std::shared_ptr<const bricks::BrickCache> cache;
  together(mpi, [&] { compositor.emplace(compositeName); });

  if (!cacheDir.empty()) {
    // Rank 0 makes sure the cache is there and current; then every rank opens it.
    together(mpi, [&] {
      if (mpi.rank() == 0) (void)scene::openBrickCache(view, cacheDir, progress);
    });
    // Rank 0 checked every brick as it opened (or wrote) the cache; the others check the
    // ones they will read, below.
    bricks::BrickCache::Opened opened;
    together(mpi, [&] {
      opened = bricks::BrickCache::open(cacheDir, scene::brickCacheKey(view.mesh, budget), view.mesh.array, 0, false);
      if (!opened.cache) throw Error("--brick-cache " + cacheDir + ": " + opened.whyNot);
    });
    cache = opened.cache;
    summary = opened.cache->summary();
    budget = opened.cache->budget();
    whole = opened.partition;
  } else {
    // Every rank reads the file and cuts it the same way (the partition does not depend
    // on the thread count), then keeps only its own bricks.
    together(mpi, [&] {
      auto mesh = std::make_shared<const TetMesh>(scene::loadMesh(view.mesh, scene::ArraysNeeded::Mapped));
      summary = summarize(*mesh);
      if (!budget.given()) budget = defaultBudget(mesh->cellCount(), mpi.size());
      whole = std::make_shared<const bricks::BrickPartition>(
          bricks::partitionMesh(std::move(mesh), bricks::makeBudget(budget), {progress && mpi.rank() == 0, 0}));
    });
  }
  // Every rank must have cut the same bricks, or their shares would not agree.
  together(mpi, [&] { requireSamePartition(mpi, *whole); });
  const double loadSeconds = secondsSince(t0);
  const RankRegions regions = assignRanks(*whole, mpi.size());
  if (cache)  // every rank takes part (a collective); rank 0 checked them all already
    together(mpi, [&] {
      if (mpi.rank() == 0) return;
      if (std::string why = cache->checkBricks(regions.bricks[std::size_t(mpi.rank())]); !why.empty())
        throw Error("--brick-cache " + cacheDir + ": " + why);
    });
  std::shared_ptr<const bricks::BrickPartition> mine = subPartition(*whole, regions, mpi.rank());
  out.cells = summary.cells;

  scene::FrameRenderer renderer;
  scene::Frame frame;
  const auto t1 = Clock::now();
  together(mpi, [&] {
    if (mine->bricks.empty()) {
      // Nothing of the mesh here: a transparent image (the scene, for the camera).
      view.rendererOptions.bricks = budget;
      frame.scene = scene::makeScene(summary, view);
      frame.image = ImageRGBA(frame.scene.width, frame.scene.height);
      scene::ViewOptions resolved = view;
      scene::resolveRenderer(resolved);
      frame.renderer = resolved.renderer;
    } else {
      frame = renderer.render(summary, mine, budget, view, progress && mpi.rank() == 0);
    }
  });
  const double renderSeconds = secondsSince(t1);
  // The ranks front to back in this view: their subtrees' boxes in the bricks' order.
  const std::vector<int> order = rankOrder(*whole, regions, frame.scene.camera);
  whole.reset();  // the other ranks' bricks (those held in memory) go

  together(mpi, [&] { out.image = compositor->composite(frame.image, order, out.composite); });
  out.scene = frame.scene;
  out.renderer = frame.renderer;
  out.stats = frame.stats;
  out.array = summary.arrays.at(frame.scene.array);
  // Every rank's share and times, for rank 0's --stats.
  const std::vector<double> bricks = mpi.gather(double(mine->bricks.size()));
  const std::vector<double> cells = mpi.gather(double(regions.cells[std::size_t(mpi.rank())]));
  const std::vector<double> render = mpi.gather(renderSeconds);
  const std::vector<double> load = mpi.gather(loadSeconds);
  for (std::size_t r = 0; r < bricks.size(); ++r) out.ranks.push_back({bricks[r], cells[r], render[r], load[r]});
  return out;
}

}  // namespace ptvr::mpi
