#include "stages/OrderStage.h"

#include <cstdint>
#include <vector>

#include "core/Error.h"
#include "render/Counters.h"
#include "sort/SorterRegistry.h"
#include "stages/GpuBuffer.h"

namespace ptvr {

OrderStage::OrderStage(StageOwner owner, std::string sorterName)
    : owner_(std::move(owner)), sorterName_(std::move(sorterName)),
      sorter_(createGpuResidentSorter(sorterName_)) {}

void OrderStage::checkFits(const std::string& where, std::size_t cells, const BufferLimits& limits) {
  checkBufferFits(where + ": the order buffer (" + std::to_string(cells) + " cells x 4 bytes)",
                  bufferBytes(cells, 4), limits.maxShaderStorageBlockSize);
}

GLuint OrderStage::update(const TetMesh& mesh, const SortView& view, const VisibleCells& visible,
                          FrameStats& stats) {
  // The sorter lives as long as the stage; its view-independent work is redone only for
  // a new mesh, and an order of another mesh is never reused.
  const bool prepare = prepared_.refresh(meshKey(mesh), [&] { sorter_->prepare(mesh); });
  if (prepare) order_.reset();
  if (!sorter_->onGpu())
    buffer_.get(mesh.cellCount(), [&] {
      return makeDynamicBuffer(nullptr, mesh.tets.size() * sizeof(std::uint32_t), owner_.label + " order");
    });
  const OrderKey key{view, visible.version};
  const bool reuse = !order_.stale(key);
  const bool skipSort = reuse || visible.count == 0;
  std::size_t uploadedBytes = 0;
  if (!skipSort) {
    sort(mesh, view, visible, stats);
    if (!sorter_->onGpu()) uploadedBytes = visible.count * sizeof(std::uint32_t);
    order_.store(key, {});
  }
  // The buffer the draw reads the order from: the sorter's own (bitonic, no CPU round
  // trip; sort() ends with the barrier that makes it visible to the draw, and the buffer
  // holds the last order until the next sort) or ours.
  const GLuint buffer = sorter_->onGpu() ? sorter_->glOrderBuffer() : buffer_.value().id();
  if (sorter_->onGpu())
    stats.notes.push_back("sorter: " + sorter_->name() + ": order stays on the GPU");
  if (reuse) stats.notes.push_back("sort skipped: view and visible cells unchanged");
  else if (visible.count == 0 && mesh.cellCount() > 0)
    stats.notes.push_back("sort skipped: every cell is culled");
  stats.setCounter(counter::kSorterPrepares, prepare ? 1.0 : 0.0);
  stats.setCounter(counter::kOrderBytesUploaded, double(uploadedBytes));
  stats.setCounter(counter::kSortSkipped, skipSort ? 1.0 : 0.0);
  return buffer;
}

void OrderStage::sort(const TetMesh& mesh, const SortView& view, const VisibleCells& visible,
                      FrameStats& stats) {
  const std::string who = owner_.renderer + "::render: --sorter " + sorterName_;
  const bool filterAfterSort = sorter_->ordersThroughNeighbors() && visible.count < mesh.cellCount();
  SortResult sorted =
      sorter_->sort(view, filterAfterSort ? std::span<const std::uint32_t>() : visible.cells);
  if (filterAfterSort) {
    if (sorter_->onGpu())
      throw Error(who + " orders through neighbours on the GPU; its order cannot be filtered");
    std::vector<std::uint8_t> drawn(mesh.cellCount(), 0);
    for (const std::uint32_t c : visible.cells) drawn[c] = 1;
    std::erase_if(sorted.order, [&](std::uint32_t c) { return !drawn[c]; });
    stats.notes.push_back("sort: " + sorter_->name() + " ordered all " +
                          std::to_string(mesh.cellCount()) +
                          " cells and the culled ones were dropped from the order, so that "
                          "culling leaves the order of the drawn cells as it is");
  }
  stats.setCounter(counter::kCellsSorted, double(filterAfterSort ? mesh.cellCount() : visible.count));
  if (sorter_->onGpu()) {
    if (sorter_->glOrderBuffer() == 0)
      throw Error(who + " keeps its order on the GPU but has no order buffer");
  } else {
    if (sorted.order.size() != visible.count)
      throw Error(who + " returned " + std::to_string(sorted.order.size()) + " cells of " +
                  std::to_string(visible.count));
    glNamedBufferSubData(buffer_.value().id(), 0, GLsizeiptr(sorted.order.size() * sizeof(std::uint32_t)),
                         sorted.order.data());
  }
  for (const auto& note : sorted.notes) stats.notes.push_back("sorter: " + note);
}

std::size_t OrderStage::bytes() const { return buffer_.has() ? storageBytes(buffer_.value()) : 0; }

}  // namespace ptvr
