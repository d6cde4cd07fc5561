#include "core/MeshSummary.h"

namespace ptvr {

MeshSummary summarize(const TetMesh& mesh) {
  MeshSummary s;
  s.sourcePath = mesh.sourcePath;
  s.bounds = mesh.bounds();
  s.cells = mesh.cellCount();
  s.vertices = mesh.vertexCount();
  for (std::size_t a = 0; a < mesh.arrays.size(); ++a) {
    s.arrays.push_back(mesh.arrays[a].name);
    s.ranges.push_back(mesh.range(a));
  }
  return s;
}

}  // namespace ptvr
