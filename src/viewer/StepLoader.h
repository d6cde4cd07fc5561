#pragma once
// Decodes the steps of a series for the viewer on a thread of its own, in the order the
// viewer last asked for, and never makes the caller wait: take() hands out a step only
// when it is ready. Unlike the Prefetcher (a fixed order, played once), the wanted steps
// change at any time (scrubbing, stepping back, looping); steps no longer wanted are
// dropped, so at most want().size() decoded steps are held, plus the one being decoded.
#include <condition_variable>
#include <cstddef>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "io/Series.h"
#include "play/Prefetcher.h"

namespace ptvr::viewer {

class StepLoader {
public:
  explicit StepLoader(const Series& series);  // `series` must outlive the loader
  ~StepLoader();                               // stops the thread (after the step in hand)
  StepLoader(const StepLoader&) = delete;
  StepLoader& operator=(const StepLoader&) = delete;

  // The steps wanted, most urgent first (indices into the series; others are ignored).
  void want(const std::vector<std::size_t>& steps);
  // Step k if it is decoded (it leaves the loader), else nullopt; never waits. A step
  // that failed comes out as an item with an error.
  std::optional<PrefetchItem> take(std::size_t k);
  bool ready(std::size_t k) const;
  std::size_t held() const;  // decoded steps waiting

private:
  void loop();

  const Series& series_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::size_t> wanted_;
  std::map<std::size_t, PrefetchItem> done_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace ptvr::viewer
