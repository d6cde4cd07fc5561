#pragma once
// The one mesh a played series is shown on (the Player, the viewer). It starts as a copy
// of the series' base step. A decoded step of the same topology replaces its scalars in
// place and bumps PointArray::revision, so a renderer uploads only them; a step of
// another topology replaces the mesh object, allocated while the old one lives so that it
// is a new object with a new TetMesh::id(), and a renderer uploads it whole.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

#include "core/TetMesh.h"
#include "io/Series.h"

namespace ptvr {

struct TopologyChange {
  std::size_t oldVertices = 0, newVertices = 0, oldCells = 0, newCells = 0;
};

class StepMesh {
public:
  // `series` must outlive this object.
  explicit StepMesh(const Series& series);

  // Puts a decoded step in (its scalars and, for another topology, its mesh are moved
  // out of `data`); says what changed when the topology did.
  std::optional<TopologyChange> install(StepData& data);
  // Bumps the revision with the same values: the next frame uploads the scalars again.
  void touch() { mesh_->arrays[0].revision = ++revision_; }

  TetMesh& mesh() { return *mesh_; }
  const TetMesh& mesh() const { return *mesh_; }

private:
  const Series& series_;
  std::unique_ptr<TetMesh> mesh_;
  TopologyKey key_;
  std::uint64_t revision_ = 0;
};

}  // namespace ptvr
