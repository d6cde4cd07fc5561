#pragma once
// A time series in the viewer, GL-free: the step on screen, the step asked for, what the
// StepLoader should decode next (prefetching in playing order), and play / pause / loop
// with an optional rate cap. The render loop calls update() once per iteration and never
// waits for a step: a step is shown once it is decoded, its scalars replacing those of the
// one mesh on screen (play/StepMesh.h), or a new mesh for another topology.
//
// What happens is reported through Events as it happens (a step shown, a step that could
// not be read, the global range scan done), so that the view points at the new mesh
// before anything draws it.
#include <cstddef>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>

#include "core/Clock.h"
#include "io/Series.h"
#include "play/RangeScan.h"
#include "play/StepMesh.h"
#include "viewer/FrameScheduler.h"
#include "viewer/StepLoader.h"

namespace ptvr::viewer {

class SeriesPlayback {
public:
  struct Events {
    // Step `step` is on screen in `mesh` (a new object when the topology changed; then
    // `message` says so).
    std::function<void(const TetMesh& mesh, std::size_t step, bool topologyChanged, const std::string& message)>
        shown;
    // The step asked for could not be read ("step K: why").
    std::function<void(const std::string& error)> failed;
    // --tf-range global: the scan over every step finished.
    std::function<void(const RangeScan& scan)> scanned;
  };

  // `series` must outlive the playback. `globalRange`: scan every step for the
  // transfer-function range in the background (a script waits for it).
  SeriesPlayback(const Series& series, bool globalRange, Events events);

  // Once per loop iteration: the range scan, the step asked for, and playback (the next
  // step is asked for once the current one has been rendered, see `frames`, and, when the
  // rate is capped, is due).
  void update(const FrameScheduler& frames);

  // Asks for step k; it is shown once decoded: at once when it already is and `takeNow`,
  // else by a later update().
  void goTo(std::size_t k, bool takeNow = true);
  void stepBy(int dir);  // pauses, then the step after (+1) or before (-1), as looping allows
  void togglePlay();
  void pause() { playing_ = false; }
  void setLoop(bool on);
  float& rate() { return rate_; }  // steps per second at most; 0: as fast as it renders

  // A script's `step K` (shown by a later update(), so that its errors name the line) and
  // `play N` (N steps, each rendered, no rate cap).
  void scriptStep(std::size_t k);
  void scriptPlay(int steps);
  // Whether a script's step / play is not done: a step to show, steps to play, or the
  // frame of the step on screen still to render.
  bool scriptBusy(const FrameScheduler& frames) const {
    return target_.has_value() || scriptPlayLeft_ > 0 || frames.next().has_value();
  }
  bool scanning() const { return scan_.valid(); }
  // How long the event loop may sleep: until the next step is due, briefly while waiting
  // for the loader or the scan, else a quarter second.
  double idleTimeout() const;

  const Series& series() const { return series_; }
  std::size_t size() const { return series_.size(); }
  const TetMesh& mesh() const { return mesh_.mesh(); }
  std::size_t step() const { return step_; }          // on screen
  std::size_t position() const { return position_; }  // last asked for
  std::optional<std::size_t> target() const { return target_; }
  bool playing() const { return playing_; }
  bool loop() const { return loop_; }
  double ioWait() const { return ioWait_; }  // of the step on screen
  double decode() const { return decode_; }
  int topologyChanges() const { return topologyChanges_; }
  // The step after (dir +1) or before (dir -1) k, wrapping around when looping.
  std::optional<std::size_t> following(std::size_t k, int dir) const;
  // What the loader was last asked to decode, most urgent first.
  const std::vector<std::size_t>& wanted() const { return wanted_; }

private:
  void requestSteps();
  void takeTarget();
  void install(StepData& data);

  const Series& series_;
  Events events_;
  StepMesh mesh_;
  StepLoader loader_;
  std::size_t step_ = 0;
  std::size_t position_ = 0;
  std::optional<std::size_t> target_;  // asked for, not decoded yet
  Clock::time_point targetSince_ = Clock::now();
  bool targetTried_ = false;  // takeTarget looked for target_ at least once
  Clock::time_point nextDue_ = Clock::now();
  bool playing_ = false, loop_ = true;
  float rate_ = 10.0f;
  double ioWait_ = 0, decode_ = 0;
  int topologyChanges_ = 0;
  std::future<RangeScan> scan_;
  int scriptPlayLeft_ = 0;  // a script's `play N`: steps still to show
  std::vector<std::size_t> wanted_;
};

}  // namespace ptvr::viewer
