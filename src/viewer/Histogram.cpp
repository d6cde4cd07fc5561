#include "viewer/Histogram.h"

#include <algorithm>
#include <cmath>

namespace ptvr::viewer {

const std::vector<std::uint64_t>& Histogram::update(const TetMesh& mesh, std::size_t array, double lo, double hi,
                                                    std::size_t bins) {
  bins = std::max<std::size_t>(bins, 1);
  const bool hasArray = array < mesh.arrays.size();
  const Key key{mesh.id(), array, hasArray ? mesh.arrays[array].revision : 0, lo, hi, bins};
  if (has_ && key == key_) return counts_;
  counts_.assign(bins, 0);
  if (hasArray) {
    const double width = hi - lo;
    for (const float f : mesh.arrays[array].values) {
      const double v = f;
      if (!(v >= lo && v <= hi)) continue;
      const std::size_t b = width > 0 ? std::min(bins - 1, std::size_t((v - lo) / width * double(bins))) : 0;
      ++counts_[b];
    }
  }
  peak_ = counts_.empty() ? 0 : *std::max_element(counts_.begin(), counts_.end());
  key_ = key;
  has_ = true;
  return counts_;
}

std::vector<float> Histogram::heights(bool log) const {
  std::vector<float> h(counts_.size(), 0.0f);
  if (peak_ == 0) return h;
  for (std::size_t i = 0; i < counts_.size(); ++i)
    h[i] = log ? float(std::log1p(double(counts_[i])) / std::log1p(double(peak_)))
               : float(double(counts_[i]) / double(peak_));
  return h;
}

}  // namespace ptvr::viewer
