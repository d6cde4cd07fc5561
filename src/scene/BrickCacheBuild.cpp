#include "scene/BrickCacheBuild.h"

#include <iostream>
#include <memory>

#include "bricks/BrickPartition.h"
#include "core/Clock.h"
#include "core/Error.h"
#include "io/NumberFormat.h"

namespace ptvr::scene {

bricks::CacheKey brickCacheKey(const MeshOptions& mesh, const bricks::BudgetOptions& budget, const std::string& who) {
  bricks::CacheKey key;
  key.source = io::identifyFile(mesh.path, who);
  key.q = io::identifyFile(mesh.qFile, who);
  key.array = mesh.array;
  key.format = mesh.format;
  key.timeStep = mesh.timeStep;
  key.sanitize = mesh.sanitize;
  key.budget = budget;
  return key;
}

BrickCacheBuild buildBrickCache(const MeshOptions& options, ArraysNeeded needed, const bricks::BudgetOptions& given,
                                const std::string& dir, bool progress, const std::string& who) {
  if (!given.given()) throw Error(who + " " + dir + ": making a brick cache needs --brick-cells N or --gpu-memory SIZE");
  const bricks::Budget budget = bricks::makeBudget(given);  // option errors before the read
  const bricks::CacheKey key = brickCacheKey(options, given, who);
  BrickCacheBuild out;
  auto t0 = Clock::now();
  auto mesh = std::make_shared<const TetMesh>(loadMesh(options, needed));
  out.readSeconds = secondsSince(t0);
  const MeshSummary summary = summarize(*mesh);
  out.cells = mesh->cellCount();
  out.vertices = mesh->vertexCount();
  out.arrays = mesh->arrays.size();
  t0 = Clock::now();
  // The partition lets go of the mesh as soon as it is cut (a one-brick partition is the
  // mesh itself).
  const bricks::BrickPartition p = bricks::partitionMesh(std::move(mesh), budget, {progress, 0});
  out.cutSeconds = secondsSince(t0);
  out.bricks = p.bricks.size();
  out.cellsAdded = p.stats.cellsAdded();
  t0 = Clock::now();
  out.bytes = bricks::writeBrickCache(p, summary, key, dir, {progress, 0});
  out.writeSeconds = secondsSince(t0);
  return out;
}

// `--brick-cache DIR`: the cache opened, after writing it when it is absent, stale or
// corrupt (which needs a budget). Says on stderr what it found and did.
bricks::BrickCache::Opened openBrickCache(const ViewOptions& view, const std::string& dir, bool progress) {
  const bricks::BudgetOptions& given = view.rendererOptions.bricks;
  if (given.given()) (void)bricks::makeBudget(given);  // the options' own errors first, named
  const bricks::CacheKey key = brickCacheKey(view.mesh, given);
  bricks::BrickCache::Opened opened = bricks::BrickCache::open(dir, key, view.mesh.array);
  if (opened.cache) return opened;
  // Without a budget, a cache whose manifest could be read is cut again as it was.
  const bricks::BudgetOptions budget = given.given() ? given : opened.cutWith.value_or(bricks::BudgetOptions{});
  if (!budget.given())
    throw Error("--brick-cache " + dir + ": " + opened.whyNot +
                "; give --brick-cells N or --gpu-memory SIZE to write it");
  std::cerr << "ptvr: brick cache " << dir << ": " << opened.whyNot << "; writing it"
            << (given.given() ? "" : " with the budget it was cut with") << "\n";
  const BrickCacheBuild built = buildBrickCache(view.mesh, ArraysNeeded::Mapped, budget, dir, progress);
  std::cerr << "ptvr: brick cache " << dir << ": wrote " << built.bricks << " bricks, "
            << io::mib(double(built.bytes)) << " (read " << built.readSeconds << " s, cut " << built.cutSeconds
            << " s, write " << built.writeSeconds << " s)\n";
  opened = bricks::BrickCache::open(dir, brickCacheKey(view.mesh, budget), view.mesh.array);
  if (!opened.cache) throw Error("--brick-cache " + dir + ": the cache just written does not open: " + opened.whyNot);
  return opened;
}

}  // namespace ptvr::scene
