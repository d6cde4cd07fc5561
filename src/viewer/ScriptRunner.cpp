#include "viewer/ScriptRunner.h"

#include "core/Error.h"

namespace ptvr::viewer {

void ScriptRunner::tick(ViewState& state, SeriesPlayback* series, const FrameScheduler& frames, ScriptHost& host) {
  if (wait_ && !waiting(series, frames)) wait_ = false;
  if (waitFrames_ > 0)
    --waitFrames_;
  else if (pos_ < actions_.size() && !waiting(series, frames))
    run(actions_[pos_++], state, series, host);
}

void ScriptRunner::run(const ScriptAction& a, ViewState& state, SeriesPlayback* series, ScriptHost& host) {
  using K = ScriptAction::Kind;
  try {
    if ((a.kind == K::Step || a.kind == K::Play) && !series)
      throw Error(std::string(a.kind == K::Step ? "step" : "play") + ": the viewer shows one mesh, not a time series");
    switch (a.kind) {
      case K::Orbit: host.apply(state.orbit(a.a, a.b)); break;
      case K::Zoom: host.apply(state.zoom(a.a)); break;
      case K::Pan: host.apply(state.pan(a.a, a.b)); break;
      case K::Reset: host.apply(state.resetCamera()); break;
      case K::Set: host.set(a.key, a.text); break;
      case K::Tf:
        if (a.tf.op == TfEdit::Op::Load)
          host.loadTf(a.tf.path, a.tf.name);
        else
          host.apply(state.editTf(a.tf));
        break;
      case K::WaitFrames: waitFrames_ = int(a.a); break;
      case K::Screenshot: host.screenshot(a.text); break;
      case K::WindowShot: host.windowShot(a.text); break;
      case K::CameraOut: host.cameraOut(); break;
      case K::Quit: host.quit(); break;
      case K::Step: {
        const std::size_t n = series->size();
        if (std::size_t(a.a) >= n)
          throw Error("step: " + std::to_string(std::size_t(a.a)) + ": the series has " + std::to_string(n) +
                      " steps (0.." + std::to_string(n - 1) + ")");
        where_ = a.where;
        wait_ = true;
        series->scriptStep(std::size_t(a.a));
        break;
      }
      case K::Play:
        where_ = a.where;
        wait_ = true;
        series->scriptPlay(int(a.a));
        break;
    }
  } catch (const Error& e) {
    throw Error(a.where + ": " + e.what());
  }
}

}  // namespace ptvr::viewer
