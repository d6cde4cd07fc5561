// BackgroundBuild (stages/BackgroundBuild.h): no work for the stored key; a frame that
// may not lag is always exact (it waits); a frame that may lag gets the last value while
// a slow build runs on its own thread, and the next frame after it finishes gets the new
// value; one job at a time, the newest key next. The builds here block on promises, so
// the order of events is the test's, not the scheduler's.
#include <chrono>
#include <future>
#include <stdexcept>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "stages/BackgroundBuild.h"

using namespace ptvr;

TEST(BackgroundBuildTest, StoredKeyCostsNothingAndNoLagIsExact) {
  BackgroundBuild<int, std::string> b;
  int builds = 0;
  auto make = [&](std::string v) { return [&builds, v] { ++builds; return v; }; };
  EXPECT_EQ(b.get(1, make("one"), true).value, "one");  // nothing stored: built here
  EXPECT_EQ(b.get(1, make("unused"), true).value, "one");
  EXPECT_TRUE(b.holds(1));
  EXPECT_EQ(builds, 1);
  const auto r = b.get(2, make("two"), false);
  EXPECT_TRUE(r.current);
  EXPECT_EQ(r.value, "two");
}

TEST(BackgroundBuildTest, ASlowBuildLagsThenLands) {
  BackgroundBuild<int, std::string> b(/*budgetSeconds=*/0.0);  // every build counts as slow
  // A first build that takes measurable time, so that it counts as slower than 0.
  b.get(1, [] { std::this_thread::sleep_for(std::chrono::milliseconds(1)); return std::string("one"); }, true);
  std::promise<void> release;
  std::shared_future<void> gate = release.get_future().share();
  std::promise<void> started;
  auto startedF = started.get_future();
  auto slow = [gate, &started] {
    started.set_value();
    gate.wait();
    return std::string("two");
  };
  const auto lag = b.get(2, slow, true);
  EXPECT_FALSE(lag.current);
  EXPECT_EQ(lag.value, "one");  // the last value while the job runs
  EXPECT_TRUE(b.building());
  startedF.wait();
  // Another key while the job runs: still the old value, no second job.
  EXPECT_EQ(b.get(3, [] { return std::string("three"); }, true).value, "one");
  release.set_value();
  // Once finished, the job's value is adopted; key 3 is then next (another job).
  while (b.building()) {
    const auto r = b.get(3, [] { return std::string("three"); }, true);
    if (!r.current && r.value == "two") break;
    std::this_thread::yield();
  }
  // A frame that may not lag waits and is exact.
  const auto exact = b.get(3, [] { return std::string("three"); }, false);
  EXPECT_TRUE(exact.current);
  EXPECT_EQ(exact.value, "three");
}

TEST(BackgroundBuildTest, AFastBuildNeverLags) {
  BackgroundBuild<int, int> b(/*budgetSeconds=*/10.0);
  b.get(1, [] { return 1; }, true);
  const auto r = b.get(2, [] { return 2; }, true);  // the last build was fast: here, now
  EXPECT_TRUE(r.current);
  EXPECT_EQ(r.value, 2);
  EXPECT_FALSE(b.building());
}

TEST(BackgroundBuildTest, AJobsErrorReachesTheCaller) {
  BackgroundBuild<int, int> b(0.0);
  b.get(1, [] { std::this_thread::sleep_for(std::chrono::milliseconds(1)); return 1; }, true);
  b.get(2, []() -> int { throw std::runtime_error("job failed"); }, true);
  EXPECT_THROW(b.get(2, [] { return 2; }, false), std::runtime_error);
}
