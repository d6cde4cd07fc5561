#include "scene/FrameRenderer.h"

#include "core/Clock.h"
#include "core/Error.h"

namespace ptvr::scene {

Frame FrameRenderer::render(const TetMesh& mesh, const ViewOptions& view, bool progress) {
  const auto t0 = Clock::now();
  return render(makeScene(mesh, view), view, progress, t0);
}

Frame FrameRenderer::render(const bricks::BrickCache::Opened& cache, const ViewOptions& given, bool progress) {
  if (!cache.cache) throw Error("FrameRenderer: the brick cache is not open (" + cache.whyNot + ")");
  return render(cache.cache->summary(), cache.partition, cache.cache->budget(), given, progress);
}

Frame FrameRenderer::render(const MeshSummary& summary, std::shared_ptr<const bricks::BrickPartition> bricks,
                            const bricks::BudgetOptions& budget, const ViewOptions& given, bool progress) {
  const auto t0 = Clock::now();
  ViewOptions view = given;
  if (!view.rendererOptions.bricks.given()) view.rendererOptions.bricks = budget;
  Scene scene = makeScene(summary, view);
  scene.bricks = std::move(bricks);
  return render(std::move(scene), std::move(view), progress, t0);
}

Frame FrameRenderer::render(Scene scene, ViewOptions view, bool progress, Clock::time_point t0) {
  resolveRenderer(view);
  Frame frame;
  frame.renderer = view.renderer;
  frame.scene = std::move(scene);
  frame.rendererOptions = makeRendererOptions(view);
  frame.rendererOptions.progress = progress;
  if (!renderer_ || name_ != view.renderer || !(options_ == frame.rendererOptions)) {
    renderer_.reset();  // the old one's context goes before a new one is made
    renderer_ = RendererRegistry::instance().create(view.renderer, frame.rendererOptions);
    name_ = view.renderer;
    options_ = frame.rendererOptions;
  }
  frame.image = renderer_->render(frame.scene, frame.stats);
  if (!view.rendererChoice.empty())
    frame.stats.notes.insert(frame.stats.notes.begin(), "renderer: " + view.renderer + " (--renderer auto: " +
                                                            view.rendererChoice + ")");
  frame.seconds = secondsSince(t0);
  return frame;
}

}  // namespace ptvr::scene
