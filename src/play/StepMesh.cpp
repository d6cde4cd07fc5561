#include "play/StepMesh.h"

#include <utility>

namespace ptvr {

StepMesh::StepMesh(const Series& series)
    : series_(series), mesh_(std::make_unique<TetMesh>(series.base())), key_(series.baseTopology()) {
  mesh_->arrays.at(0).revision = ++revision_;
}

std::optional<TopologyChange> StepMesh::install(StepData& data) {
  if (data.topology == key_ && (!data.mesh || sameTopology(*data.mesh, *mesh_))) {
    PointArray& a = mesh_->arrays[0];
    a.values = std::move(data.scalars.values);
    a.name = std::move(data.scalars.name);
    a.revision = ++revision_;
    return std::nullopt;
  }
  std::unique_ptr<TetMesh> next;
  if (data.mesh) {
    next = std::make_unique<TetMesh>(std::move(*data.mesh));
    next->arrays.assign(1, std::move(data.scalars));
  } else {
    next = std::make_unique<TetMesh>(series_.base());
    next->arrays[0] = std::move(data.scalars);
  }
  next->arrays[0].revision = ++revision_;
  const TopologyChange change{mesh_->vertexCount(), next->vertexCount(), mesh_->cellCount(),
                              next->cellCount()};
  mesh_ = std::move(next);
  key_ = data.topology;
  return change;
}

}  // namespace ptvr
