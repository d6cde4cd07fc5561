#pragma once
// The wall clock every phase, progress bar and playback rate is measured with, and the one
// secondsSince.
#include <chrono>

namespace ptvr {

using Clock = std::chrono::steady_clock;

inline double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace ptvr
