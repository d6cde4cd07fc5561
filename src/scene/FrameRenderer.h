#pragma once
// One frame as `ptvr render` makes it, for every front end that renders a mesh from the
// shared options (the CLI's render command, Python's ptvr.render): the scene from
// makeScene, the renderer from the registry with makeRendererOptions, the image. The
// renderer is kept between frames while the renderer name and options stay the same, so
// its GL context, uploads and caches are reused; other options make a new one.
#include <memory>
#include <string>

#include "bricks/BrickCache.h"
#include "core/Clock.h"
#include "core/Image.h"
#include "core/TetMesh.h"
#include "render/FrameStats.h"
#include "render/Renderer.h"
#include "render/Scene.h"
#include "scene/ViewOptions.h"

namespace ptvr::scene {

struct Frame {
  std::string renderer;  // the renderer that drew it (`auto` resolved)
  Scene scene;  // points at the mesh given to render()
  RendererOptions rendererOptions;
  ImageRGBA image;  // premultiplied RGBA, row 0 at the top
  FrameStats stats;
  // Wall-clock seconds of the whole call: the scene, the renderer when one is made (its
  // GL context), and every phase of the frame; what `--stats` prints as "frame".
  double seconds = 0;
};

class FrameRenderer {
public:
  // `progress`: a progress bar on stderr for long renders (RendererOptions::progress).
  // Throws Error naming the option at fault, or the renderer's Error.
  Frame render(const TetMesh& mesh, const ViewOptions& view, bool progress = false);
  // The same for bricks on disk (bricks/BrickCache.h), without the mesh: the scene from
  // the cache's summary, drawn from its bricks, with the cache's budget when the view
  // gives none.
  Frame render(const bricks::BrickCache::Opened& cache, const ViewOptions& view, bool progress = false);
  // The same for any bricks of a mesh known by its summary (an MPI rank's share,
  // mpi/RankRegions.h), cut with `budget` when the view gives none.
  Frame render(const MeshSummary& summary, std::shared_ptr<const bricks::BrickPartition> bricks,
               const bricks::BudgetOptions& budget, const ViewOptions& view, bool progress = false);
  // The renderer the last frame drew with (null before the first).
  const Renderer* renderer() const { return renderer_.get(); }

private:
  // The frame of a made scene; `t0`: when the caller began (Frame::seconds counts from it,
  // the scene included).
  Frame render(Scene scene, ViewOptions view, bool progress, Clock::time_point t0);
  std::string name_;
  RendererOptions options_;
  std::unique_ptr<Renderer> renderer_;
};

}  // namespace ptvr::scene
