#pragma once
// The brick cache from the command line's side (bricks/BrickCache.h): the key a mesh's
// options give, and the one-time conversion `ptvr convert --bricks DIR` and `ptvr render
// --brick-cache DIR` (on first use, or when the cache is stale) both run: read the mesh,
// cut it into bricks, write them, let go of both.
#include <cstddef>
#include <string>

#include "bricks/BrickBudget.h"
#include "bricks/BrickCache.h"
#include "scene/ViewOptions.h"

namespace ptvr::scene {

// The key of a cache of the mesh `mesh` names, cut with `budget`. Throws Error naming the
// file when it cannot be read.
// `who` starts the messages ("--brick-cache", "convert --bricks").
bricks::CacheKey brickCacheKey(const MeshOptions& mesh, const bricks::BudgetOptions& budget,
                               const std::string& who = "--brick-cache");

struct BrickCacheBuild {
  std::size_t cells = 0, vertices = 0;  // the mesh's
  std::size_t bricks = 0, cellsAdded = 0, arrays = 0;
  std::size_t bytes = 0;  // written
  double readSeconds = 0, cutSeconds = 0, writeSeconds = 0;
};

// Reads the mesh (the arrays `needed` says), cuts it with `budget` (which must be given)
// and writes the cache `dir`. Throws Error naming the option, the file or the cause.
BrickCacheBuild buildBrickCache(const MeshOptions& mesh, ArraysNeeded needed, const bricks::BudgetOptions& budget,
                                const std::string& dir, bool progress, const std::string& who = "--brick-cache");

// `--brick-cache DIR`: the cache opened, after writing it when it is absent, stale,
// truncated or corrupt (with the view's budget, or the one a readable manifest says it
// was cut with; none: Error saying what to give). Says on stderr what it found and did.
bricks::BrickCache::Opened openBrickCache(const ViewOptions& view, const std::string& dir, bool progress);

}  // namespace ptvr::scene
