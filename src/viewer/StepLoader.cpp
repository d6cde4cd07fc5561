#include "viewer/StepLoader.h"

#include <algorithm>

namespace ptvr::viewer {

StepLoader::StepLoader(const Series& series) : series_(series), thread_([this] { loop(); }) {}

StepLoader::~StepLoader() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void StepLoader::want(const std::vector<std::size_t>& steps) {
  {
    std::lock_guard lock(mutex_);
    wanted_.clear();
    for (std::size_t k : steps)
      if (k < series_.size() && std::find(wanted_.begin(), wanted_.end(), k) == wanted_.end())
        wanted_.push_back(k);
    for (auto it = done_.begin(); it != done_.end();)
      it = std::find(wanted_.begin(), wanted_.end(), it->first) == wanted_.end() ? done_.erase(it) : std::next(it);
  }
  changed_.notify_all();
}

std::optional<PrefetchItem> StepLoader::take(std::size_t k) {
  std::lock_guard lock(mutex_);
  const auto it = done_.find(k);
  if (it == done_.end()) return std::nullopt;
  PrefetchItem item = std::move(it->second);
  done_.erase(it);
  // Taken: no longer wanted, or the thread would decode it again.
  wanted_.erase(std::remove(wanted_.begin(), wanted_.end(), k), wanted_.end());
  return item;
}

bool StepLoader::ready(std::size_t k) const {
  std::lock_guard lock(mutex_);
  return done_.count(k) > 0;
}

std::size_t StepLoader::held() const {
  std::lock_guard lock(mutex_);
  return done_.size();
}

void StepLoader::loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    std::optional<std::size_t> next;
    changed_.wait(lock, [&] {
      if (stop_) return true;
      for (std::size_t k : wanted_)
        if (!done_.count(k)) {
          next = k;
          return true;
        }
      return false;
    });
    if (stop_) return;
    lock.unlock();
    PrefetchItem item = decodeStep(series_, *next);
    lock.lock();
    // Kept only if still wanted (the viewer may have moved on while it was decoded).
    if (std::find(wanted_.begin(), wanted_.end(), *next) != wanted_.end()) done_[*next] = std::move(item);
  }
}

}  // namespace ptvr::viewer
