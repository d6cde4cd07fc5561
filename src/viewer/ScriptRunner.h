#pragma once
// Runs a parsed script (Script.h) against the view, GL-free, one action per event-loop
// iteration: camera moves and `set` change the ViewState (a `set` through the host, the
// same way the panel's combos go), `step` and `play` drive the SeriesPlayback and hold
// the script until their steps are shown and rendered, `wait-frames` holds it for frames;
// what needs the window or the renderer (shots, camera-out, quit) is the host's.
// Errors while running end the session: Error("<file>:<line>: ...").
#include <string>
#include <vector>

#include "viewer/FrameScheduler.h"
#include "viewer/Script.h"
#include "viewer/SeriesPlayback.h"
#include "viewer/ViewState.h"

namespace ptvr::viewer {

// What a script needs from the viewer beyond the view state.
class ScriptHost {
public:
  virtual ~ScriptHost() = default;
  // ViewState::set and carrying out what changed (the panel's way too).
  virtual void set(const std::string& key, const std::string& value) = 0;
  // Carries out what a camera move changed.
  virtual void apply(Changes changes) = 0;
  virtual void screenshot(const std::string& path) = 0;   // the renderer's image
  virtual void windowShot(const std::string& path) = 0;   // the window, after this frame
  virtual void cameraOut() = 0;                           // the view as render options
  // A preset file as the panel loads it: one that cannot be read shows its message and
  // leaves the transfer function as it was (the session goes on).
  virtual void loadTf(const std::string& path, const std::string& presetName) = 0;
  virtual void quit() = 0;
};

class ScriptRunner {
public:
  explicit ScriptRunner(std::vector<ScriptAction> actions = {}) : actions_(std::move(actions)) {}

  // Whether the next iteration has work: an action ready to run, or frames to wait
  // (the event loop then polls instead of sleeping).
  bool ready(const SeriesPlayback* series, const FrameScheduler& frames) const {
    return (pos_ < actions_.size() && !waiting(series, frames)) || waitFrames_ > 0;
  }
  // Once per iteration, after the series' update: ends a step / play that is done, then
  // counts down wait-frames or runs the next action.
  void tick(ViewState& state, SeriesPlayback* series, const FrameScheduler& frames, ScriptHost& host);
  // The step / play action the script waits on ("<file>:<line>"), or null: a step that
  // cannot be read then ends the session there.
  const std::string* waitingOn() const { return wait_ ? &where_ : nullptr; }

private:
  // A step / play waits until its steps are shown; any script waits for the global range
  // scan (so that its images do not depend on the scan's speed).
  bool waiting(const SeriesPlayback* series, const FrameScheduler& frames) const {
    return series && (series->scanning() || (wait_ && series->scriptBusy(frames)));
  }
  void run(const ScriptAction& a, ViewState& state, SeriesPlayback* series, ScriptHost& host);

  std::vector<ScriptAction> actions_;
  std::size_t pos_ = 0;
  int waitFrames_ = 0;
  bool wait_ = false;  // a step / play is not done yet
  std::string where_;  // its line
};

}  // namespace ptvr::viewer
