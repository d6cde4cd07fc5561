#include "play/RangeScan.h"

#include <algorithm>
#include <chrono>

#include "core/Clock.h"
#include "core/Error.h"

namespace ptvr {

RangeScan scanSeriesRange(const Series& series, const std::vector<std::size_t>& steps,
                          const std::function<void(std::size_t, std::size_t)>& progress) {
  const auto t0 = Clock::now();
  RangeScan scan;
  bool any = false;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    try {
      const StepData d = series.loadStep(steps[i]);
      const auto& v = d.scalars.values;
      if (!v.empty()) {
        const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
        scan.range.lo = any ? std::min(scan.range.lo, *lo) : *lo;
        scan.range.hi = any ? std::max(scan.range.hi, *hi) : *hi;
        any = true;
      }
      ++scan.scanned;
    } catch (const Error& e) {
      scan.errors.push_back(e.what());
    }
    if (progress) progress(i + 1, steps.size());
  }
  scan.seconds = secondsSince(t0);
  return scan;
}

}  // namespace ptvr
