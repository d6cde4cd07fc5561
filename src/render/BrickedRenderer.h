#pragma once
// Bricks (issue #18): a renderer that draws a mesh as the bricks of its k-d partition
// (bricks/BrickPartition.h), each by an instance of the renderer asked for, into
// premultiplied float RGBA composited front to back in the view's brick order (exact for
// disjoint boxes; core/ImageComposite.h). RendererRegistry::create() makes one whenever
// RendererOptions::bricks asks for bricks, so every front end has them; it is named like
// the renderer it wraps.
//
// - The partition is made on the first frame of a mesh, and again when its geometry or
//   an array's values (a new time step) change; phase "bricks". A mesh the budget does
//   not cut is one brick, drawn by one renderer on the mesh itself: nothing added.
// - Resident bricks (bricks/BrickResidency.h) keep a renderer each, so their uploads,
//   sorter preparation and tables stay between frames; the others stream, in visibility
//   order, through one renderer that uploads each anew every frame ("bricks streamed",
//   "bytes streamed").
// - A brick is drawn only into the pixels its box covers (bricks/BrickScreen.h), and left
//   out ("bricks hidden") when every one of them is already at least kHiddenAlpha opaque:
//   what it could add is then under 1 − kHiddenAlpha per channel.
// - Bricks on disk (Scene::bricks, a brick cache: bricks/BrickCache.h) are drawn as they
//   are; a resident one is read once and kept, the streamed ones are read every frame by
//   a reader thread one brick ahead of the drawing (bricks/BrickPrefetch.h; phase "read
//   wait": the time the drawing waited for it; "bytes read").
// - Stats: the phases are summed over the bricks, plus "bricks" and "composite"; the
//   counters are summed too, except "threads", "iso surfaces" and "tf tables pending"
//   (the largest), "sort skipped" (the smallest: 1 only when every brick reused its
//   order) and "steps per ray" (averaged over the rays); notes are kept once each.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bricks/BrickBudget.h"
#include "bricks/BrickPartition.h"
#include "bricks/BrickPrefetch.h"
#include "bricks/BrickResidency.h"
#include "render/Renderer.h"

namespace ptvr {

class BrickedRenderer : public Renderer {
public:
  using Make = std::function<std::unique_ptr<Renderer>()>;
  static constexpr float kHiddenAlpha = 1.f - 1.f / 4096.f;

  // `make` makes one instance of the wrapped renderer, named `name`.
  BrickedRenderer(std::string name, Make make, bricks::Budget budget, bricks::PartitionOptions partition);
  ~BrickedRenderer() override;
  std::string name() const override { return name_; }
  ImageRGBA render(const Scene& scene, FrameStats& stats) override;

  // The partition the last frame drew (null before the first).
  const bricks::BrickPartition* partition() const { return active_.get(); }

  // What a partition was cut from: the mesh's identity and counts and every array's
  // revision (bricks carry every point array, interpolated at the cuts). A partition is
  // cut again when it differs (mpi/RankRenderer.h keys on it too).
  struct Source {
    std::uint64_t id = 0;
    std::size_t vertices = 0, cells = 0;
    std::vector<std::uint64_t> revisions;
    bool operator==(const Source&) const = default;
    static Source of(const TetMesh& mesh);
  };

private:
  void repartition(const TetMesh& mesh, FrameStats& stats);
  // Makes `p` the partition drawn: a new one drops the old bricks' renderers and meshes.
  void activate(std::shared_ptr<const bricks::BrickPartition> p);
  Renderer& rendererFor(std::size_t brick);
  struct Tally;
  // Brick b's mesh for this frame: the partition's, the resident one kept since it was
  // read, or the streamed one the prefetch read (at `position` of its order).
  std::shared_ptr<const TetMesh> brickMesh(std::size_t b, bricks::BrickPrefetch* prefetch, std::size_t position,
                                           Tally& tally);
  void report(const Tally& tally, FrameStats& stats) const;

  std::string name_;
  Make make_;
  bricks::Budget budget_;
  bricks::PartitionOptions partitionOptions_;
  Source source_;
  std::shared_ptr<const bricks::BrickPartition> partition_;  // made here from Scene::mesh
  std::shared_ptr<const bricks::BrickPartition> active_;     // the one drawn (partition_ or Scene::bricks)
  bricks::Residency residency_;
  std::vector<std::unique_ptr<Renderer>> resident_;  // per brick; null for streamed ones
  std::vector<std::shared_ptr<const TetMesh>> residentMeshes_;  // per resident brick, once read
  std::vector<double> residentGpuBytes_;              // each resident renderer's last "gpu bytes"
  std::unique_ptr<Renderer> streaming_;
  double streamingGpuBytes_ = 0;
};

}  // namespace ptvr
