#include "viewer/SeriesPlayback.h"

#include <algorithm>
#include <chrono>

namespace ptvr::viewer {

SeriesPlayback::SeriesPlayback(const Series& series, bool globalRange, Events events)
    : series_(series), events_(std::move(events)), mesh_(series), loader_(series) {
  step_ = position_ = series.baseStep();
  if (globalRange) {
    std::vector<std::size_t> all(series.size());
    for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
    scan_ = std::async(std::launch::async, [&series, all] { return scanSeriesRange(series, all); });
  }
  requestSteps();
}

std::optional<std::size_t> SeriesPlayback::following(std::size_t k, int dir) const {
  const std::size_t n = size();
  if (dir > 0) {
    if (k + 1 < n) return k + 1;
    return loop_ && n > 1 ? std::optional<std::size_t>(0) : std::nullopt;
  }
  if (k > 0) return k - 1;
  return loop_ && n > 1 ? std::optional<std::size_t>(n - 1) : std::nullopt;
}

void SeriesPlayback::goTo(std::size_t k, bool takeNow) {
  target_ = k;
  position_ = k;
  targetSince_ = Clock::now();
  targetTried_ = false;
  if (takeNow) takeTarget();
  if (target_) requestSteps();
}

void SeriesPlayback::stepBy(int dir) {
  playing_ = false;
  if (const auto k = following(position_, dir)) goTo(*k);
}

void SeriesPlayback::togglePlay() {
  playing_ = !playing_;
  nextDue_ = Clock::now();
  requestSteps();
}

void SeriesPlayback::setLoop(bool on) {
  loop_ = on;
  requestSteps();
}

void SeriesPlayback::scriptStep(std::size_t k) {
  playing_ = false;
  goTo(k, /*takeNow=*/false);
}

void SeriesPlayback::scriptPlay(int steps) {
  playing_ = false;
  scriptPlayLeft_ = steps;
  requestSteps();
}

// What the loader should decode, most urgent first: the step asked for, then the next
// steps in playing order (kPrefetchAhead of them), and the one before when paused (so
// that stepping either way finds its step decoded).
void SeriesPlayback::requestSteps() {
  constexpr int kPrefetchAhead = 2;
  std::vector<std::size_t> wanted;
  if (target_) wanted.push_back(*target_);
  std::size_t k = position_;
  for (int i = 0; i < kPrefetchAhead; ++i) {
    const auto n = following(k, +1);
    if (!n) break;
    wanted.push_back(k = *n);
  }
  if (!playing_ && scriptPlayLeft_ == 0)
    if (const auto p = following(position_, -1)) wanted.push_back(*p);
  wanted_ = wanted;
  loader_.want(wanted);
}

// Shows the step asked for if it has been decoded; never waits.
void SeriesPlayback::takeTarget() {
  if (!target_) return;
  std::optional<PrefetchItem> item = loader_.take(*target_);
  // I/O wait: how long the loop had to go on without the step, from the first time it
  // looked for it (0 when the loader had it ready).
  const bool first = !targetTried_;
  targetTried_ = true;
  if (!item) {
    if (first) targetSince_ = Clock::now();
    return;
  }
  ioWait_ = first ? 0.0 : secondsSince(targetSince_);
  decode_ = item->decodeSeconds;
  target_.reset();
  requestSteps();
  if (!item->data) {
    if (events_.failed) events_.failed("step " + std::to_string(item->step) + ": " + item->error);
    return;
  }
  install(*item->data);
}

// The step's scalars into the mesh on screen, or a new mesh for a new topology
// (play/StepMesh.h, shared with the Player).
void SeriesPlayback::install(StepData& data) {
  const auto change = mesh_.install(data);
  std::string message;
  if (change) {
    message = "step " + std::to_string(data.step) + ": topology changed (" + std::to_string(change->oldCells) +
              " -> " + std::to_string(change->newCells) + " cells): everything uploaded again";
    ++topologyChanges_;
  }
  step_ = data.step;
  if (events_.shown) events_.shown(mesh_.mesh(), step_, change.has_value(), message);
}

void SeriesPlayback::update(const FrameScheduler& frames) {
  if (scan_.valid() && scan_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    const RangeScan r = scan_.get();
    if (events_.scanned) events_.scanned(r);
  }
  takeTarget();
  const bool scripted = scriptPlayLeft_ > 0;
  if (target_ || (!playing_ && !scripted) || frames.next()) return;
  if (!scripted && rate_ > 0 && Clock::now() < nextDue_) return;
  const auto k = following(position_, +1);
  if (!k) {  // the last step, not looping
    playing_ = false;
    scriptPlayLeft_ = 0;
    return;
  }
  if (scripted) --scriptPlayLeft_;
  if (rate_ > 0)
    nextDue_ = std::max(nextDue_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_)),
                        Clock::now());
  goTo(*k);
}

double SeriesPlayback::idleTimeout() const {
  if (!playing_ && !target_ && !scan_.valid() && scriptPlayLeft_ == 0) return 0.25;
  if (playing_ && !target_ && rate_ > 0) {
    const double due = std::chrono::duration<double>(nextDue_ - Clock::now()).count();
    return std::clamp(due, 0.001, 0.25);
  }
  return 0.002;  // waiting for the loader or the scan
}

}  // namespace ptvr::viewer
