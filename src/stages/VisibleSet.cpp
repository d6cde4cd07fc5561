#include "stages/VisibleSet.h"

#include <string>

#include "render/Counters.h"

namespace ptvr {

std::span<const std::uint32_t> VisibleSet::emptySpace(const Input& in) {
  const ValuesKey values = valuesKey(in.mesh, in.array);
  const std::vector<ScalarRange>& ranges = ranges_.get(values, [&] {
    return cellScalarRanges(in.mesh, in.mesh.arrays[in.array].values);
  });
  EmptySpaceKey key{values, in.tf, std::vector<float>(in.isoValues.begin(), in.isoValues.end()),
                    in.volume};
  if (visible_.stale(key)) {
    std::vector<std::uint32_t> visible = visibleCells(in.tf, ranges, in.isoValues, in.volume);
    // A change that leaves the same cells visible keeps the version, so the last order
    // stays usable.
    if (!visible_.has() || visible != visible_.value()) ++version_;
    visible_.store(key, std::move(visible));
  }
  return visible_.value();
}

VisibleCells VisibleSet::update(const Input& in, FrameStats& stats) {
  const TetMesh& mesh = in.mesh;
  if (data_.refresh(arrayKey(mesh, in.array), [] {})) ++version_;
  VisibleCells out;
  out.count = mesh.cellCount();
  if (cull_) {
    const std::span<const std::uint32_t> visible = emptySpace(in);
    out.count = visible.size();
    if (out.count < mesh.cellCount()) out.cells = visible;
  }
  out.emptyCulled = mesh.cellCount() - out.count;
  if (cull_ && out.count > 0) {
    const CellBlocks& blocks = blocks_.get(meshKey(mesh), [&] { return buildCellBlocks(mesh); });
    const FrustumSelection selection = selectBlocks(blocks, clipPlanes(in.localToClip));
    if (selection.blocksOutside > 0) {
      inView_ = cellsInFrustum(blocks, selection, out.cells, mesh.cellCount());
      out.count = inView_.size();
      out.cells = inView_;
      out.version.frustum = in.localToClip;
    }
  }
  out.outsideView = mesh.cellCount() - out.emptyCulled - out.count;
  out.version.cells = version_;
  stats.setCounter(counter::kCellsCulled, double(out.emptyCulled));
  stats.setCounter(counter::kCellsOutsideView, double(out.outsideView));
  stats.setCounter(counter::kCellsDrawn, double(out.count));
  meshCells_ = mesh.cellCount();
  iso_ = !in.isoValues.empty();
  volume_ = in.volume;
  last_ = out;
  return out;
}

void VisibleSet::addNotes(FrameStats& stats) const {
  if (last_.version.frustum)
    stats.notes.push_back("cull: " + std::to_string(last_.outsideView) +
                          " cells lie in blocks outside the view frustum");
  if (cull_)
    stats.notes.push_back("cull: " + std::to_string(last_.emptyCulled) + " of " +
                          std::to_string(meshCells_) +
                          (!iso_     ? std::string(" cells have zero opacity over their scalar range")
                           : volume_ ? std::string(" cells have zero opacity and no iso-value over their scalar range")
                                     : std::string(" cells hold no iso-value (volume off)")));
}

}  // namespace ptvr
