#pragma once
// Reads a frame's streamed bricks ahead of the renderer, in the order it draws them, on a
// reader thread (issue #18: "I/O overlaps rendering through reader threads, as playback
// does"): while brick i is drawn, brick i+1 is read. At most `ahead` bricks are read and
// not yet taken, so the host holds ahead + 1 streamed bricks at most.
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "bricks/BrickPartition.h"

namespace ptvr::bricks {

class BrickPrefetch {
public:
  BrickPrefetch(const BrickPartition& partition, std::vector<std::size_t> order, std::size_t ahead = 1);
  ~BrickPrefetch();  // stops the reader and waits for it
  BrickPrefetch(const BrickPrefetch&) = delete;
  BrickPrefetch& operator=(const BrickPrefetch&) = delete;

  // The mesh of order[i], waiting for the reader when it is not read yet; rethrows the
  // reader's Error for it. Calls come with increasing i: the positions passed over are
  // dropped (not read, or freed when they were).
  std::shared_ptr<const TetMesh> take(std::size_t i);
  // Seconds take() waited for the reader, over the frame so far.
  double waitSeconds() const { return waited_; }
  std::size_t size() const { return order_.size(); }

private:
  void run();

  const BrickPartition& partition_;
  std::vector<std::size_t> order_;
  std::size_t ahead_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::shared_ptr<const TetMesh>> ready_;
  std::vector<std::exception_ptr> failed_;
  std::vector<char> done_;
  std::size_t consumed_ = 0;  // positions below it are taken or passed over
  bool stop_ = false;
  double waited_ = 0;
  std::thread reader_;
};

}  // namespace ptvr::bricks
