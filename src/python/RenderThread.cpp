#include "python/RenderThread.h"

namespace ptvr::python {

RenderThread& RenderThread::instance() {
  static RenderThread thread;
  return thread;
}

RenderThread::~RenderThread() { stop(); }

void RenderThread::run(std::function<void(scene::FrameRenderer&)> job) {
  std::packaged_task<void()> task([this, job = std::move(job)] {
    if (!renderer_) renderer_ = std::make_unique<scene::FrameRenderer>();
    job(*renderer_);
  });
  std::future<void> done = task.get_future();
  {
    std::lock_guard lock(mutex_);
    if (!thread_.joinable()) {
      stopping_ = false;
      thread_ = std::thread([this] { loop(); });
    }
    jobs_.push_back(std::move(task));
  }
  wake_.notify_one();
  done.get();
}

void RenderThread::stop() {
  {
    std::lock_guard lock(mutex_);
    if (!thread_.joinable()) return;
    stopping_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void RenderThread::loop() {
  for (;;) {
    std::packaged_task<void()> task;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
      if (jobs_.empty()) break;  // stopping, and every queued job has run
      task = std::move(jobs_.front());
      jobs_.pop_front();
    }
    task();
  }
  renderer_.reset();  // the GL context goes on the thread it was current on
}

}  // namespace ptvr::python
