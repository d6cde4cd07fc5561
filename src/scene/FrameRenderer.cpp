#include "scene/FrameRenderer.h"

#include "core/Clock.h"

namespace ptvr::scene {

Frame FrameRenderer::render(const TetMesh& mesh, const ViewOptions& given, bool progress) {
  const auto t0 = Clock::now();
  ViewOptions view = given;
  resolveRenderer(view);
  Frame frame;
  frame.renderer = view.renderer;
  frame.scene = makeScene(mesh, view);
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
