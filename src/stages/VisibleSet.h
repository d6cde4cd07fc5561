#pragma once
// Which cells a frame sorts and draws, GL-free: empty-space culling
// (culling/EmptySpaceCulling.h) leaves out the cells whose scalar range is transparent
// and holds no iso-value (volume off: every cell that holds none), frustum culling
// (culling/FrustumCulling.h) the blocks of cells outside the view. The cells left out
// contribute nothing, so the image is the same with culling off.
//
// What is recomputed when: the per-cell ranges once per mesh, array and revision; the
// empty-space list when those or the opacity curve (node x and opacity; colour and unit
// distance do not matter), the iso-values or the volume switch change; the cell blocks
// once per mesh; the frustum test per view, O(blocks), plus O(cells kept) when some block
// is outside.
//
// The result carries a version (VisibleCells::version) for what is downstream of it, the
// order above all: it changes when the set can have changed, and only then. Its `cells`
// part changes when the mesh or the array changes (a new set, whatever its ids) and when
// a recomputed empty-space list differs from the last one (a new time step or transfer
// function that leaves the same cells visible keeps the version); its `frustum` part is
// the local-to-clip matrix when frustum culling left cells out, so any change of view or
// projection then counts.
//
// A frame that may lag (Input::mayLag, from Scene::interactive) keeps the last
// empty-space list while a recomputation that took longer than a frame runs in the
// background (stages/BackgroundBuild.h), for the same mesh and array only; the counter
// "tf tables pending" says so.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>

#include "core/TransferFunction.h"
#include "culling/EmptySpaceCulling.h"
#include "culling/FrustumCulling.h"
#include "render/FrameStats.h"
#include "stages/BackgroundBuild.h"
#include "stages/MeshKey.h"
#include "stages/StageCache.h"

namespace ptvr {

struct VisibleVersion {
  std::uint64_t cells = 0;              // the mesh, array and empty-space list
  std::optional<glm::dmat4> frustum;    // local-to-clip when frustum culling left cells out
  bool operator==(const VisibleVersion&) const = default;
};

struct VisibleCells {
  // The visible cells' ids, ascending; empty when every cell is visible (count equals the
  // mesh's cell count), as Sorter::sort takes "all".
  std::span<const std::uint32_t> cells;
  std::size_t count = 0;        // cells to draw
  std::size_t emptyCulled = 0;  // left out by empty-space culling
  std::size_t outsideView = 0;  // left out by frustum culling
  VisibleVersion version;
};

class VisibleSet {
public:
  // cull false: every cell is visible (`--cull off`); the version still follows the mesh.
  explicit VisibleSet(bool cull) : cull_(cull) {}

  struct Input {
    const TetMesh& mesh;
    std::size_t array;
    const TransferFunction& tf;
    std::span<const float> isoValues;  // ascending, in float (stages/SceneUniforms.h)
    bool volume = true;                // false: only cells that hold an iso-value
    glm::dmat4 localToClip{1.0};       // mesh-local (offset) coordinates to clip space
    bool mayLag = false;               // Scene::interactive
  };
  // The cells to draw. Sets the counters "cells culled", "cells outside the view" and
  // "cells drawn". The span stays valid until the next update().
  VisibleCells update(const Input& in, FrameStats& stats);

  // Notes on what the last update() left out ("cull: ..."), for the frame's stats.
  void addNotes(FrameStats& stats) const;

private:
  struct EmptySpaceKey {
    ValuesKey values;
    TransferFunction tf;  // compared by its opacity curve only
    std::vector<float> iso;
    bool volume = true;
    bool operator==(const EmptySpaceKey& o) const {
      return values == o.values && sameOpacityCurve(tf, o.tf) && iso == o.iso && volume == o.volume;
    }
  };
  std::span<const std::uint32_t> emptySpace(const Input& in, FrameStats& stats);

  bool cull_;
  StageCache<ArrayKey> data_;  // what the version's `cells` counts from
  using Cells = std::shared_ptr<const std::vector<std::uint32_t>>;
  StageCache<ValuesKey, std::shared_ptr<const std::vector<ScalarRange>>> ranges_;
  BackgroundBuild<EmptySpaceKey, Cells> visible_;
  Cells shown_;                         // the list the version counts
  std::optional<ArrayKey> shownArray_;  // the mesh and array it is of
  StageCache<MeshKey, CellBlocks> blocks_;
  std::vector<std::uint32_t> inView_;
  std::uint64_t version_ = 0;
  // for addNotes
  std::size_t meshCells_ = 0;
  VisibleCells last_;
  bool iso_ = false, volume_ = true;
};

}  // namespace ptvr
