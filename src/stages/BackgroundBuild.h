#pragma once
// A stage's value with the key it was built from, like StageCache (StageCache.h), that
// may be rebuilt on a thread of its own: while the viewer drags a transfer-function
// point, a frame may draw with the value of the last edit (one edit behind) instead of
// waiting for a table that takes longer than a frame to build. GL-free.
//
// get(key, make, mayLag):
//   - the stored value when its key is `key` (no work);
//   - else, when `mayLag` (a frame of an interaction, Scene::interactive), a value is
//     stored and the last build took longer than the budget: the stored value, stale,
//     while make() runs on a thread of its own for `key` (one job at a time: a job for
//     an older key finishes first, then the newest key gets the next one);
//   - else make() on this thread, after waiting for any job (so a frame that may not lag
//     is always exact).
// A finished job's value is adopted at the start of the next get().
//
// Synchronisation: make() must own copies of everything it reads (it is moved into the
// job and may run on another thread); its result comes back only through the job's
// std::future, whose get() happens after the job has finished (the future's shared
// state is the only thing both threads touch). Everything else — key, value, timings —
// is read and written only by the thread that calls get(). The destructor waits for a
// running job.
#include <chrono>
#include <future>
#include <optional>
#include <utility>

namespace ptvr {

template <class Key, class Value>
class BackgroundBuild {
public:
  explicit BackgroundBuild(double budgetSeconds = 1.0 / 30.0) : budget_(budgetSeconds) {}
  BackgroundBuild(const BackgroundBuild&) = delete;
  BackgroundBuild& operator=(const BackgroundBuild&) = delete;
  ~BackgroundBuild() {
    if (job_) job_->result.wait();
  }

  struct Result {
    const Value& value;
    bool current;  // built from `key`; false: an older key's, while a job builds this one
  };

  template <class Make>
  Result get(const Key& key, Make make, bool mayLag) {
    if (job_ && job_->result.wait_for(std::chrono::seconds(0)) == std::future_status::ready) adopt();
    if (key_ && *key_ == key) return {*value_, true};
    if (mayLag && value_ && lastSeconds_ > budget_) {
      if (!job_) {
        job_.emplace(Job{key, std::async(std::launch::async, [make = std::move(make)]() mutable {
                           const auto t0 = std::chrono::steady_clock::now();
                           Value v = make();
                           return Built{std::move(v), secondsSince(t0)};
                         })});
      }
      return {*value_, false};
    }
    if (job_) {
      job_->result.wait();
      adopt();
      if (*key_ == key) return {*value_, true};
    }
    const auto t0 = std::chrono::steady_clock::now();
    value_.emplace(make());
    lastSeconds_ = secondsSince(t0);
    key_ = key;
    return {*value_, true};
  }

  // The stored value was built from `key` (get() would return it without work, unless a
  // finished job is adopted first).
  bool holds(const Key& key) const { return key_ && *key_ == key && !job_; }
  bool has() const { return value_.has_value(); }
  bool building() const { return job_.has_value(); }
  double lastSeconds() const { return lastSeconds_; }  // the last build's time, either thread

private:
  struct Built {
    Value value;
    double seconds;
  };
  struct Job {
    Key key;
    std::future<Built> result;
  };
  static double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  // A job's exception reaches the caller here, as a synchronous make()'s would.
  void adopt() {
    Job job = std::move(*job_);
    job_.reset();
    Built b = job.result.get();
    value_.emplace(std::move(b.value));
    lastSeconds_ = b.seconds;
    key_ = std::move(job.key);
  }

  double budget_;
  std::optional<Key> key_;
  std::optional<Value> value_;
  std::optional<Job> job_;
  double lastSeconds_ = 0;
};

}  // namespace ptvr
