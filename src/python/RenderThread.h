#pragma once
// The one thread that renders for Python. Its FrameRenderer (scene/FrameRenderer.h), and
// with it the headless GL context, is made on the first frame and reused by every later
// one; the GL context is only ever current on this thread. Python threads hand it jobs
// and wait with the GIL released, so rendering from several threads is safe: the frames
// run one after the other, in the order they were asked for.
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>

#include "scene/FrameRenderer.h"

namespace ptvr::python {

class RenderThread {
public:
  static RenderThread& instance();
  ~RenderThread();

  // Runs `job` on the render thread and waits for it; an exception it throws is rethrown
  // here. Call with the GIL released; `job` must not touch Python objects.
  void run(std::function<void(scene::FrameRenderer&)> job);
  // Ends the thread after the jobs already queued; the renderer and its GL context go on
  // that thread. A later run() starts a new thread (and context). Python calls it at exit.
  void stop();

private:
  RenderThread() = default;
  void loop();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::packaged_task<void()>> jobs_;
  bool stopping_ = false;
  std::thread thread_;
  std::unique_ptr<scene::FrameRenderer> renderer_;  // touched only on thread_
};

}  // namespace ptvr::python
