#pragma once
// What the stages key their caches on (stages/StageCache.h): a mesh, one of its arrays,
// and that array's values. TetMesh::id() is new for every mesh object and after every
// invalidate(); the counts are kept beside it as the renderers always did, so a mesh
// edited without invalidate() is still not mistaken for the one uploaded. GL-free.
#include <cstddef>
#include <cstdint>

#include "core/TetMesh.h"

namespace ptvr {

// The geometry and the cells.
struct MeshKey {
  std::uint64_t id = 0;
  std::size_t vertices = 0, cells = 0;
  bool operator==(const MeshKey&) const = default;
};

// The geometry, the cells and which array is mapped.
struct ArrayKey {
  MeshKey mesh;
  std::size_t array = 0;
  bool operator==(const ArrayKey&) const = default;
};

// ... and that array's values (PointArray::revision: a new time step in place).
struct ValuesKey {
  ArrayKey array;
  std::uint64_t revision = 0;
  bool operator==(const ValuesKey&) const = default;
};

inline MeshKey meshKey(const TetMesh& mesh) {
  return {mesh.id(), mesh.vertexCount(), mesh.cellCount()};
}
inline ArrayKey arrayKey(const TetMesh& mesh, std::size_t array) {
  return {meshKey(mesh), array};
}
// `array` must be an index into mesh.arrays.
inline ValuesKey valuesKey(const TetMesh& mesh, std::size_t array) {
  return {arrayKey(mesh, array), mesh.arrays[array].revision};
}

}  // namespace ptvr
