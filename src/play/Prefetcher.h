#pragma once
// Decodes the steps of a series ahead of playback on a reader thread of its own, into a
// bounded queue: at most `depth` decoded steps wait in the queue, and one more is being
// decoded, so the memory held is at most (depth + 1) steps (peakBytes() says what was
// held). depth 0 reads synchronously: next() decodes in the caller's thread.
//
// A step that fails to load (missing, corrupt) comes out as an item with an error, in its
// place in the order; the reader carries on with the next step.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "io/Series.h"

namespace ptvr {

struct PrefetchItem {
  std::size_t step = 0;
  std::optional<StepData> data;  // empty when the step failed
  std::string error;             // why it failed
  double decodeSeconds = 0;      // what the reader spent on it (also when it failed)
};

// Loads step `step` of `series` (Series::loadStep), timed; a failure becomes the item's
// error instead of an exception. What the Prefetcher and the viewer's StepLoader run on
// their reader threads.
PrefetchItem decodeStep(const Series& series, std::size_t step);

class Prefetcher {
public:
  // Plays `order` (indices into `series`, which must outlive the prefetcher).
  Prefetcher(const Series& series, std::vector<std::size_t> order, std::size_t depth);
  ~Prefetcher();  // stops the reader and waits for it
  Prefetcher(const Prefetcher&) = delete;
  Prefetcher& operator=(const Prefetcher&) = delete;

  // The next step of the order, waiting for the reader if need be; nullopt after the last.
  std::optional<PrefetchItem> next();
  std::size_t depth() const { return depth_; }
  // The most bytes of decoded steps held at once (queue + the one handed out last).
  std::size_t peakBytes() const;
  std::size_t peakQueued() const;  // the most steps waiting in the queue at once

private:
  void readerLoop();

  const Series& series_;
  std::vector<std::size_t> order_;
  std::size_t depth_;
  std::size_t handed_ = 0;  // items returned by next()

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<PrefetchItem> queue_;
  std::size_t queuedBytes_ = 0, lastBytes_ = 0, peakBytes_ = 0, peakQueued_ = 0;
  bool stop_ = false;
  std::thread reader_;
};

}  // namespace ptvr
