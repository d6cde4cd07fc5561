#pragma once
// The histogram the transfer-function editor draws its curve over: counts of the mapped
// array's vertex values in equal bins over a range, recomputed only when the mesh, the
// array, its values (a new time step), the range or the bin count change. GL-free.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/TetMesh.h"

namespace ptvr::viewer {

class Histogram {
public:
  // Counts over [lo, hi] (values outside are left out; lo == hi: one bin holding every
  // value equal to it). Returns the counts, `bins` of them.
  const std::vector<std::uint64_t>& update(const TetMesh& mesh, std::size_t array, double lo, double hi,
                                           std::size_t bins);
  // The largest count of the last update (0 when empty).
  std::uint64_t peak() const { return peak_; }
  // The counts as bar heights in [0,1], linear or log (log(1 + n) / log(1 + peak)).
  std::vector<float> heights(bool log) const;

private:
  struct Key {
    std::uint64_t mesh = 0;
    std::size_t array = 0;
    std::uint64_t revision = 0;
    double lo = 0, hi = 0;
    std::size_t bins = 0;
    bool operator==(const Key&) const = default;
  };
  bool has_ = false;
  Key key_;
  std::vector<std::uint64_t> counts_;
  std::uint64_t peak_ = 0;
};

}  // namespace ptvr::viewer
