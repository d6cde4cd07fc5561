#include "scene/FrameRenderer.h"

#include "core/Clock.h"

namespace ptvr::scene {

Frame FrameRenderer::render(const TetMesh& mesh, const ViewOptions& view, bool progress) {
  const auto t0 = Clock::now();
  Frame frame;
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
  frame.seconds = secondsSince(t0);
  return frame;
}

}  // namespace ptvr::scene
