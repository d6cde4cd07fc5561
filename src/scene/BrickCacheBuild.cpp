#include "scene/BrickCacheBuild.h"

#include <memory>

#include "bricks/BrickPartition.h"
#include "core/Clock.h"
#include "core/Error.h"

namespace ptvr::scene {

bricks::CacheKey brickCacheKey(const MeshOptions& mesh, const bricks::BudgetOptions& budget) {
  bricks::CacheKey key;
  key.source = io::identifyFile(mesh.path, "--brick-cache");
  key.q = io::identifyFile(mesh.qFile, "--brick-cache");
  key.format = mesh.format;
  key.timeStep = mesh.timeStep;
  key.sanitize = mesh.sanitize;
  key.budget = budget;
  return key;
}

BrickCacheBuild buildBrickCache(const MeshOptions& options, ArraysNeeded needed, const bricks::BudgetOptions& given,
                                const std::string& dir, bool progress) {
  if (!given.given())
    throw Error("--brick-cache " + dir + ": making a brick cache needs --brick-cells N or --gpu-memory SIZE");
  const bricks::Budget budget = bricks::makeBudget(given);  // option errors before the read
  const bricks::CacheKey key = brickCacheKey(options, given);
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

}  // namespace ptvr::scene
