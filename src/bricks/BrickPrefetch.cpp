#include "bricks/BrickPrefetch.h"

#include "core/Clock.h"
#include "core/Error.h"

namespace ptvr::bricks {

BrickPrefetch::BrickPrefetch(const BrickPartition& partition, std::vector<std::size_t> order, std::size_t ahead)
    : partition_(partition), order_(std::move(order)), ahead_(ahead < 1 ? 1 : ahead), ready_(order_.size()),
      failed_(order_.size()), done_(order_.size(), 0) {
  reader_ = std::thread([this] { run(); });
}

BrickPrefetch::~BrickPrefetch() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  reader_.join();
}

void BrickPrefetch::run() {
  for (std::size_t pos = 0; pos < order_.size(); ++pos) {
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stop_ || pos < consumed_ + ahead_; });
      if (stop_) return;
      if (pos < consumed_) continue;  // passed over before it was read
    }
    std::shared_ptr<const TetMesh> mesh;
    std::exception_ptr error;
    try {
      mesh = partition_.mesh(order_[pos]);
    } catch (...) {
      error = std::current_exception();
    }
    {
      std::lock_guard lock(mutex_);
      if (pos >= consumed_) {
        ready_[pos] = std::move(mesh);
        failed_[pos] = error;
      }
      done_[pos] = 1;
    }
    changed_.notify_all();
  }
}

std::shared_ptr<const TetMesh> BrickPrefetch::take(std::size_t i) {
  if (i >= order_.size()) throw Error("BrickPrefetch::take: position " + std::to_string(i) + " past the order");
  std::unique_lock lock(mutex_);
  if (i < consumed_) throw Error("BrickPrefetch::take: position " + std::to_string(i) + " was passed over");
  for (std::size_t p = consumed_; p < i; ++p) ready_[p].reset();
  consumed_ = i;
  changed_.notify_all();
  const auto t0 = Clock::now();
  changed_.wait(lock, [&] { return done_[i] != 0; });
  waited_ += secondsSince(t0);
  consumed_ = i + 1;
  std::shared_ptr<const TetMesh> mesh = std::move(ready_[i]);
  const std::exception_ptr error = failed_[i];
  lock.unlock();
  changed_.notify_all();
  if (error) std::rethrow_exception(error);
  return mesh;
}

}  // namespace ptvr::bricks
