#pragma once
// What a scene needs to know about a mesh without holding it: its bounds, counts, and its
// point arrays' names and ranges. Made from a mesh (summarize) or read from a brick
// cache's manifest (bricks/BrickCache.h), so a scene can be made for bricks on disk.
#include <cstddef>
#include <string>
#include <vector>

#include "core/Bounds.h"
#include "core/TetMesh.h"

namespace ptvr {

struct MeshSummary {
  std::string sourcePath;  // for messages
  Bounds bounds;           // world coordinates
  std::size_t cells = 0, vertices = 0;
  std::vector<std::string> arrays;   // point arrays' names
  std::vector<ScalarRange> ranges;   // per array
  // Index of the array called `name` (empty: the first); throws Error as TetMesh's does.
  std::size_t arrayIndex(const std::string& name) const { return findArray(arrays, name, sourcePath); }
};

// `mesh`'s summary (every array's range: one pass over its values each).
MeshSummary summarize(const TetMesh& mesh);

}  // namespace ptvr
