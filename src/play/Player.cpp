#include "play/Player.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include "core/Clock.h"
#include "core/Error.h"
#include "play/Prefetcher.h"
#include "render/Counters.h"

namespace ptvr {

namespace {

// Hands frames to the sink, on a thread of its own or inline. Results go into the
// report's records under `recordMutex`.
class FrameWriter {
public:
  FrameWriter(const FrameSink& sink, bool threaded, std::size_t queue, std::vector<FrameRecord>& records,
              std::mutex& recordMutex)
      : sink_(sink), capacity_(std::max<std::size_t>(1, queue)), records_(records), recordMutex_(recordMutex) {
    if (threaded) thread_ = std::thread([this] { loop(); });
  }
  ~FrameWriter() { finish(); }

  void push(std::size_t index, ImageRGBA image) {
    if (!thread_.joinable()) {
      write(index, image);
      return;
    }
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return queue_.size() < capacity_; });
    queue_.emplace_back(index, std::move(image));
    lock.unlock();
    changed_.notify_all();
  }
  void finish() {
    if (!thread_.joinable()) return;
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }
  bool failed() const { return failed_; }

private:
  void loop() {
    for (;;) {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return done_ || !queue_.empty(); });
      if (queue_.empty()) return;
      auto [index, image] = std::move(queue_.front());
      queue_.pop_front();
      lock.unlock();
      changed_.notify_all();
      write(index, image);
    }
  }
  void write(std::size_t index, const ImageRGBA& image) {
    FrameRecord record;
    {
      std::lock_guard lock(recordMutex_);
      record = records_[index];
    }
    const auto t0 = Clock::now();
    std::string error;
    if (sink_) {
      try {
        sink_(record, image);
      } catch (const std::exception& e) {
        error = e.what();
      }
    }
    const double seconds = secondsSince(t0);
    std::lock_guard lock(recordMutex_);
    FrameRecord& r = records_[index];
    r.t.write = seconds;
    r.written = error.empty();
    if (!error.empty()) {
      r.error = error;
      failed_ = true;
    }
  }

  const FrameSink& sink_;
  std::size_t capacity_;
  std::vector<FrameRecord>& records_;
  std::mutex& recordMutex_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<std::size_t, ImageRGBA>> queue_;
  bool done_ = false;
  std::atomic<bool> failed_{false};
  std::thread thread_;
};

}  // namespace

FrameTimes& FrameTimes::operator+=(const FrameTimes& o) {
  ioWait += o.ioWait;
  decode += o.decode;
  upload += o.upload;
  sort += o.sort;
  draw += o.draw;
  other += o.other;
  write += o.write;
  render += o.render;
  return *this;
}

std::size_t PlayReport::rendered() const {
  return std::size_t(std::count_if(frames.begin(), frames.end(), [](const auto& f) { return f.rendered; }));
}
std::size_t PlayReport::written() const {
  return std::size_t(std::count_if(frames.begin(), frames.end(), [](const auto& f) { return f.written; }));
}
std::size_t PlayReport::failed() const {
  return std::size_t(std::count_if(frames.begin(), frames.end(), [](const auto& f) { return !f.error.empty(); }));
}
FrameTimes PlayReport::totals() const {
  FrameTimes t;
  for (const auto& f : frames) t += f.t;
  return t;
}
double PlayReport::steadyRate() const {
  std::vector<double> done;
  for (const auto& f : frames)
    if (f.rendered) done.push_back(f.doneAt);
  if (done.size() < 2 || done.back() <= done.front()) return 0;
  return double(done.size() - 1) / (done.back() - done.front());
}

Player::Player(const Series& series, Renderer& renderer, const Scene& scene, PlayerConfig config)
    : series_(series), renderer_(renderer), scene_(scene), config_(std::move(config)),
      mesh_(series) {
  scene_.mesh = &mesh_.mesh();
  scene_.array = 0;
}

void Player::install(StepData& data, FrameRecord& record) {
  const auto change = mesh_.install(data);
  scene_.mesh = &mesh_.mesh();
  if (!change) return;
  record.topologyChange = true;
  record.note = "topology changed (" + std::to_string(change->oldVertices) + " -> " +
                std::to_string(change->newVertices) + " vertices, " + std::to_string(change->oldCells) +
                " -> " + std::to_string(change->newCells) + " cells): everything uploaded again";
}

namespace {

void takePhases(const FrameStats& stats, FrameTimes& t, double& scalarBytes) {
  for (const auto& [name, s] : stats.phases) {
    if (name == "upload") t.upload += s;
    else if (name == "sort") t.sort += s;
    else if (name == "draw") t.draw += s;
    else t.other += s;
  }
  for (const auto& [name, v] : stats.counters)
    if (name == counter::kScalarBytesUploaded) scalarBytes = v;
}

}  // namespace

PlayReport Player::play(const std::vector<std::size_t>& steps, const FrameSink& sink,
                        const FrameObserver& observer) {
  const auto start = Clock::now();
  PlayReport report;
  report.frames.resize(steps.size());
  report.prefetchDepth = config_.prefetch;
  std::mutex recordMutex;
  std::size_t played = 0;
  Prefetcher prefetcher(series_, steps, config_.prefetch);
  if (config_.beforeFirstFrame) config_.beforeFirstFrame(scene_);
  {
    FrameWriter writer(sink, config_.writerThread, config_.writeQueue, report.frames, recordMutex);
    for (std::size_t i = 0; i < steps.size(); ++i, played = i) {
      FrameRecord rec;
      rec.step = steps[i];
      rec.time = series_.step(steps[i]).time;
      const auto w0 = Clock::now();
      std::optional<PrefetchItem> item = prefetcher.next();
      rec.t.ioWait = secondsSince(w0);
      rec.t.decode = item->decodeSeconds;
      if (config_.agreeOnStep) {
        std::string mine = item->data ? std::string() : item->error;
        if (mine.empty() && writer.failed()) mine = "a frame could not be written";
        if (std::string agreed = config_.agreeOnStep(mine); !agreed.empty()) {
          item->data.reset();
          item->error = std::move(agreed);
        }
      }
      if (item->data) {
        try {
          const auto u0 = Clock::now();
          install(*item->data, rec);
          item.reset();
          rec.t.upload += secondsSince(u0);
          FrameStats stats;
          const auto r0 = Clock::now();
          ImageRGBA image = renderer_.render(scene_, stats);
          const double wall = secondsSince(r0);
          takePhases(stats, rec.t, rec.scalarBytes);
          rec.t.render = wall;
          rec.rendered = true;
          rec.doneAt = secondsSince(start);
          if (rec.topologyChange) ++report.topologyChanges;
          {
            std::lock_guard lock(recordMutex);
            report.frames[i] = rec;
          }
          writer.push(i, std::move(image));
        } catch (const Error& e) {
          rec.error = std::string("rendering failed: ") + e.what();
        }
      } else {
        rec.error = item->error;
      }
      if (!rec.rendered) {
        std::lock_guard lock(recordMutex);
        report.frames[i] = rec;
      }
      if (observer) observer(rec);
      // Together with others, a writer's failure counts once agreed (at the next step).
      const bool failed = !rec.error.empty() || (!config_.agreeOnStep && writer.failed());
      if (failed && config_.onError == OnError::Stop) {
        report.stopped = true;
        played = i + 1;
        break;
      }
    }
    writer.finish();
  }
  report.frames.resize(played);
  report.peakPrefetchBytes = prefetcher.peakBytes();
  report.peakPrefetchSteps = prefetcher.peakQueued();
  report.wallSeconds = secondsSince(start);
  return report;
}

double Player::staticFrameSeconds(int frames) {
  std::vector<double> seconds;
  for (int f = 0; f <= frames; ++f) {
    mesh_.touch();
    FrameStats stats;
    const auto t0 = Clock::now();
    renderer_.render(scene_, stats);
    if (f > 0) seconds.push_back(secondsSince(t0));  // frame 0 warms the renderer up
  }
  if (seconds.empty()) return 0;
  std::nth_element(seconds.begin(), seconds.begin() + std::ptrdiff_t(seconds.size() / 2), seconds.end());
  return seconds[seconds.size() / 2];
}

}  // namespace ptvr
