#pragma once
// The back-to-front order of the visible cells, in a GPU buffer the draw reads
// (sort/Sorter.h). The sorter is created once (createGpuResidentSorter: a sorter whose
// order can stay on the GPU, bitonic, leaves it there and its glOrderBuffer() is the
// buffer; the others' SortResult::order is uploaded into ours) and prepared once per mesh.
//
// No re-sort when nothing changed: while the SortView (eye, direction, parallel) and the
// visible set's version (stages/VisibleSet.h) stay the same, the order in the buffer is
// drawn again; with nothing visible there is nothing to sort.
//
// A sorter that orders through shared faces (MPVONC, Sorter::ordersThroughNeighbors)
// sorts every cell, the culled ones included, and the culled ones are dropped from its
// order afterwards: the drawn cells then keep exactly the order they have without culling
// (on a non-convex mesh a subset would change which cells start the sort, and so the
// heuristic order across gaps). Key sorters sort the visible cells themselves.
#include <cstddef>
#include <memory>
#include <string>

#include "gl/BufferLimits.h"
#include "gl/Handles.h"
#include "render/FrameStats.h"
#include "sort/Sorter.h"
#include "stages/MeshKey.h"
#include "stages/StageCache.h"
#include "stages/StageOwner.h"
#include "stages/VisibleSet.h"

namespace ptvr {

class OrderStage {
public:
  // Throws Error listing the valid names when `sorterName` is unknown.
  OrderStage(StageOwner owner, std::string sorterName);

  const Sorter& sorter() const { return *sorter_; }
  // Throws Error when the order of `cells` cells exceeds a shader storage block; `where`
  // names the mesh (MeshUpload::where).
  static void checkFits(const std::string& where, std::size_t cells, const BufferLimits& limits);

  // The buffer holding the order of `visible` (visible.count cell ids) for this view:
  // prepares the sorter for a new mesh, sorts unless the last order still holds, and
  // uploads it. Sets the counters "cells sorted" (when it sorted), "sorter prepares",
  // "order bytes uploaded" and "sort skipped", and the sorter's notes.
  GLuint update(const TetMesh& mesh, const SortView& view, const VisibleCells& visible,
                FrameStats& stats);

  // Storage this stage holds on the GPU (not the sorter's buffers), in bytes.
  std::size_t bytes() const;

private:
  struct OrderKey {
    SortView view;
    VisibleVersion visible;
    bool operator==(const OrderKey&) const = default;
  };
  void sort(const TetMesh& mesh, const SortView& view, const VisibleCells& visible,
            FrameStats& stats);

  StageOwner owner_;
  std::string sorterName_;  // as the user gave it, for messages
  std::unique_ptr<Sorter> sorter_;
  StageCache<MeshKey> prepared_;                // the mesh the sorter was prepared for
  StageCache<std::size_t, GLBuffer> buffer_;    // ours, by cell count; none when onGpu()
  StageCache<OrderKey> order_;                  // what the order in the buffer is for
};

}  // namespace ptvr
