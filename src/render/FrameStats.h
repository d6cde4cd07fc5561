#pragma once
// What a frame did, for `--stats` and `ptvr bench`: wall-clock seconds per named phase
// (in the order they ran) and named counters.
#include <string>
#include <utility>
#include <vector>

namespace ptvr {

struct FrameStats {
  std::vector<std::pair<std::string, double>> phases;    // name, seconds
  std::vector<std::pair<std::string, double>> counters;  // name, value
  std::vector<std::string> notes;

  void addPhase(std::string name, double seconds) {
    for (auto& p : phases)
      if (p.first == name) { p.second += seconds; return; }
    phases.emplace_back(std::move(name), seconds);
  }
  void setCounter(std::string name, double value) {
    for (auto& c : counters)
      if (c.first == name) { c.second = value; return; }
    counters.emplace_back(std::move(name), value);
  }
  // The counter's value, or `missing` when the renderer did not set it.
  double counter(const std::string& name, double missing = -1) const {
    for (const auto& c : counters)
      if (c.first == name) return c.second;
    return missing;
  }
  double total() const {
    double t = 0;
    for (const auto& p : phases) t += p.second;
    return t;
  }
};

}  // namespace ptvr
