#pragma once
// The VF-Ray renderer ("--renderer raycast", Maximo 2010's visible-face driven ray
// casting): one ray per pixel centre enters the mesh at a boundary face, walks it cell
// by cell through face adjacency (raycast/RayWalk.h) and integrates every cell segment
// exactly, front to back, with early ray termination. No visibility sort, so no
// visibility violations. A frame's phases:
//   "prepare"  once per mesh and array: the float walk mesh (raycast/WalkMesh.h) and the
//              Embree scene over its boundary (raycast/BoundaryEntries.h); a new time
//              step (PointArray::revision) replaces the scalars only.
//   "cull"     when the opacity curve, the iso-values or the volume switch change: one
//              byte per cell, set where the cell can contribute (culling/
//              EmptySpaceCulling.h); the others cost a step and no integration.
//   "trace"    OpenMP over 16×16 tiles. Behind Scene::front (bricks drawn before this
//              one) each ray starts as opaque as what lies in front of it, for early
//              termination; a ray already at --max-opacity is not walked.
// Counters (render/Counters.h): rays, cell segments, steps per ray, boundary entries,
// boundary re-entries, terminated rays, walk fallbacks, walk step limits, pieces, iso
// hits, cells culled, skipped boundary faces, threads. A note says which device ran and
// why.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "raycast/RaycastParams.h"
#include "render/Renderer.h"

namespace ptvr {

namespace raycast {
struct WalkMesh;
class BoundaryEntries;
class GlWalk;
class RayWalk;
struct WalkCounters;
}  // namespace raycast
struct RayMaker;

class RaycastRenderer : public Renderer {
public:
  explicit RaycastRenderer(RaycastConfig config = {});
  ~RaycastRenderer() override;
  std::string name() const override { return "raycast"; }
  ImageRGBA render(const Scene& scene, FrameStats& stats) override;

private:
  void prepare(const Scene& scene, FrameStats& stats);
  void cull(const Scene& scene, FrameStats& stats);
  // The frame's counters and notes.
  void report(const TetMesh& mesh, const raycast::WalkCounters& total, int threads, const std::string& device,
              FrameStats& stats) const;
  // --device: sets `gpu` and says which device walks and why (for the note).
  std::string chooseDevice(bool& gpu) const;
  // The CPU backend's "trace" phase; returns how its rays were walked, for the note.
  std::string traceCpu(const raycast::RayWalk& walk, const RayMaker& rayAt, const PixelRect& region, int threads,
                       ImageRGBA& image, raycast::WalkCounters& total, FrameStats& stats) const;

  RaycastConfig config_;
  // What "prepare" built, and what it was built from.
  std::unique_ptr<raycast::WalkMesh> mesh_;
  std::unique_ptr<raycast::BoundaryEntries> entries_;
  std::uint64_t meshId_ = 0, revision_ = 0;
  std::size_t array_ = 0;
  // What "cull" computed, and from what.
  std::vector<std::uint8_t> visible_;
  std::size_t culled_ = 0;
  TransferFunction cullTf_;
  std::vector<float> cullIso_;
  bool cullVolume_ = true, cullValid_ = false;
  // The GL compute backend (--device gpu), made on its first frame; what it uploaded is
  // keyed on these versions of the mesh the walk reads (mesh_ or visibleMesh_) and of
  // the cull.
  std::unique_ptr<raycast::GlWalk> gl_;
  std::uint64_t meshVersion_ = 0, cullVersion_ = 0;
  // Empty-space skipping (RaycastConfig::skipEmpty): the walk mesh of the visible cells
  // and its entry scene, made by "cull" when it leaves cells out; null: walk mesh_.
  std::unique_ptr<raycast::WalkMesh> visibleMesh_;
  std::unique_ptr<raycast::BoundaryEntries> visibleEntries_;
};

}  // namespace ptvr
