#pragma once
// The scalar range over the steps of a series (`ptvr play --tf-range global`): every step
// decoded once, min and max over all of them. Meant for a background thread: it only
// reads the series (Series::loadStep is thread-safe).
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "core/TetMesh.h"
#include "io/Series.h"

namespace ptvr {

struct RangeScan {
  ScalarRange range;             // over the steps that loaded
  std::size_t scanned = 0;       // steps that loaded
  std::vector<std::string> errors;  // one per step that did not
  double seconds = 0;
};

// `progress(done, total)` is called after each step, from the scanning thread.
RangeScan scanSeriesRange(const Series& series, const std::vector<std::size_t>& steps,
                          const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace ptvr
