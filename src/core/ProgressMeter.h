#pragma once
// How long work shows its progress on stderr: "LABEL: 37% (370/1000 UNIT)" (without the
// counts when UNIT is empty), redrawn in place on a terminal (at most ~10 times a second),
// one line per 10% otherwise. Safe to advance from several threads. Used by the reference
// renderer (tiles) and the brick partition.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

#include <unistd.h>

#include "core/Clock.h"

namespace ptvr {

class ProgressMeter {
public:
  ProgressMeter(bool enabled, std::string label, std::uint64_t total, std::string unit)
      : enabled_(enabled && total > 0), tty_(isatty(2) != 0), label_(std::move(label)),
        unit_(std::move(unit)), total_(total) {}

  // Adds `n` units of work done (the count is clamped to the total).
  void advance(std::uint64_t n = 1) {
    if (!enabled_) return;
    const std::uint64_t done = std::min(done_ += n, total_);
    const int percent = int(done * 100 / total_);
    std::lock_guard lock(mutex_);
    std::string counts;
    if (!unit_.empty())
      counts = " (" + std::to_string(done) + "/" + std::to_string(total_) + " " + unit_ + ")";
    if (tty_) {
      if (percent == lastPercent_ || (secondsSince(last_) < 0.1 && done != total_)) return;
      std::fprintf(stderr, "\r%s: %3d%%%s%s", label_.c_str(), percent, counts.c_str(),
                   done == total_ ? "\n" : "");
    } else {
      if (percent / 10 == lastPercent_ / 10) return;
      std::fprintf(stderr, "%s: %d%%%s\n", label_.c_str(), percent, counts.c_str());
    }
    lastPercent_ = percent;
    last_ = Clock::now();
  }

private:
  bool enabled_, tty_;
  std::string label_, unit_;
  std::uint64_t total_;
  std::atomic<std::uint64_t> done_{0};
  std::mutex mutex_;
  int lastPercent_ = -1;
  Clock::time_point last_ = Clock::now();
};

}  // namespace ptvr
