#include "play/Prefetcher.h"

#include <chrono>

#include "core/Clock.h"
#include "core/Error.h"

namespace ptvr {

Prefetcher::Prefetcher(const Series& series, std::vector<std::size_t> order, std::size_t depth)
    : series_(series), order_(std::move(order)), depth_(depth) {
  for (std::size_t k : order_)
    if (k >= series_.size())
      throw Error("Prefetcher: step " + std::to_string(k) + " of a series of " + std::to_string(series_.size()));
  if (depth_ > 0) reader_ = std::thread([this] { readerLoop(); });
}

Prefetcher::~Prefetcher() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  if (reader_.joinable()) reader_.join();
}

PrefetchItem decodeStep(const Series& series, std::size_t step) {
  const auto t0 = Clock::now();
  PrefetchItem item;
  item.step = step;
  try {
    item.data = series.loadStep(step);
  } catch (const std::exception& e) {
    item.error = e.what();
  }
  item.decodeSeconds = secondsSince(t0);
  return item;
}

void Prefetcher::readerLoop() {
  for (std::size_t i = 0; i < order_.size(); ++i) {
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stop_ || queue_.size() < depth_; });
      if (stop_) return;
    }
    PrefetchItem item = decodeStep(series_, order_[i]);
    const std::size_t bytes = item.data ? item.data->bytes() : 0;
    {
      std::lock_guard lock(mutex_);
      if (stop_) return;
      queue_.push_back(std::move(item));
      queuedBytes_ += bytes;
      peakBytes_ = std::max(peakBytes_, queuedBytes_ + lastBytes_);
      peakQueued_ = std::max(peakQueued_, queue_.size());
    }
    changed_.notify_all();
  }
}

std::optional<PrefetchItem> Prefetcher::next() {
  if (handed_ >= order_.size()) return std::nullopt;
  PrefetchItem item;
  if (depth_ == 0) {
    item = decodeStep(series_, order_[handed_]);
    std::lock_guard lock(mutex_);
    lastBytes_ = item.data ? item.data->bytes() : 0;
    peakBytes_ = std::max(peakBytes_, lastBytes_);
  } else {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !queue_.empty(); });
    item = std::move(queue_.front());
    queue_.pop_front();
    lastBytes_ = item.data ? item.data->bytes() : 0;
    queuedBytes_ -= lastBytes_;
    lock.unlock();
    changed_.notify_all();
  }
  ++handed_;
  return item;
}

std::size_t Prefetcher::peakBytes() const {
  std::lock_guard lock(mutex_);
  return peakBytes_;
}

std::size_t Prefetcher::peakQueued() const {
  std::lock_guard lock(mutex_);
  return peakQueued_;
}

}  // namespace ptvr
