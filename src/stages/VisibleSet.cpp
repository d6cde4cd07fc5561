#include "stages/VisibleSet.h"

#include <string>

#include "render/Counters.h"

namespace ptvr {

std::span<const std::uint32_t> VisibleSet::emptySpace(const Input& in, FrameStats& stats) {
  const ValuesKey values = valuesKey(in.mesh, in.array);
  const auto ranges = ranges_.get(values, [&] {
    return std::make_shared<const std::vector<ScalarRange>>(
        cellScalarRanges(in.mesh, in.mesh.arrays[in.array].values));
  });
  EmptySpaceKey key{values, in.tf, std::vector<float>(in.isoValues.begin(), in.isoValues.end()),
                    in.volume};
  // The job owns copies: the ranges (shared, immutable), the transfer function, the
  // iso-values and the switch.
  auto make = [ranges, tf = in.tf, iso = key.iso, volume = in.volume] {
    return Cells(std::make_shared<const std::vector<std::uint32_t>>(visibleCells(tf, *ranges, iso, volume)));
  };
  // Only the same mesh and array may lag: another's cell ids are other cells.
  const bool sameCells = shownArray_ && *shownArray_ == values.array;
  const auto got = visible_.get(key, std::move(make), in.mayLag && sameCells);
  if (!got.current) stats.setCounter(counter::kTfTablesPending, 1.0);
  const Cells visible = got.value;
  if (visible != shown_) {
    // A change that leaves the same cells visible keeps the version, so the last order
    // stays usable.
    if (!shown_ || *visible != *shown_) ++version_;
    shown_ = visible;
  }
  shownArray_ = values.array;
  return *shown_;
}

VisibleCells VisibleSet::update(const Input& in, FrameStats& stats) {
  const TetMesh& mesh = in.mesh;
  if (data_.refresh(arrayKey(mesh, in.array), [] {})) ++version_;
  VisibleCells out;
  out.count = mesh.cellCount();
  if (cull_) {
    const std::span<const std::uint32_t> visible = emptySpace(in, stats);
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
