// Series playback without a window: which steps follow (looping or not), what is asked
// of the loader, and the events for a step shown and a step that cannot be read.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "ThreeStepSeries.h"
#include "viewer/SeriesPlayback.h"

using namespace ptvr;
using namespace ptvr::viewer;

namespace {

std::string writePvd() { return test::writeThreeStepPvd("seriesplayback"); }

struct Seen {
  std::vector<std::size_t> shown;
  std::vector<std::string> failed;
};

SeriesPlayback::Events record(Seen& seen) {
  SeriesPlayback::Events e;
  e.shown = [&seen](const TetMesh&, std::size_t step, bool, const std::string&) { seen.shown.push_back(step); };
  e.failed = [&seen](const std::string& error) { seen.failed.push_back(error); };
  return e;
}

// Updates until nothing is asked for any more (the loader works meanwhile).
bool settle(SeriesPlayback& p, const FrameScheduler& frames) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  for (p.update(frames); p.target(); p.update(frames)) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

}  // namespace

TEST(SeriesPlaybackTest, FollowingStepsWrapOnlyWhenLooping) {
  const Series series = Series::open(writePvd());
  Seen seen;
  SeriesPlayback p(series, false, record(seen));
  EXPECT_EQ(p.step(), series.baseStep());
  EXPECT_EQ(p.following(2, +1), std::optional<std::size_t>(0));
  EXPECT_EQ(p.following(0, -1), std::optional<std::size_t>(2));
  // Paused at step 0: the next two in playing order, then the one before.
  EXPECT_EQ(p.wanted(), (std::vector<std::size_t>{1, 2, 2}));
  p.setLoop(false);
  EXPECT_EQ(p.following(2, +1), std::nullopt);
  EXPECT_EQ(p.following(0, -1), std::nullopt);
  EXPECT_EQ(p.wanted(), (std::vector<std::size_t>{1, 2}));
}

TEST(SeriesPlaybackTest, StepsAreShownOnceDecodedAndFailuresReported) {
  const Series series = Series::open(writePvd());
  Seen seen;
  SeriesPlayback p(series, false, record(seen));
  FrameScheduler frames;
  p.scriptStep(1);  // shown by a later update, never at once
  EXPECT_TRUE(seen.shown.empty());
  EXPECT_EQ(p.wanted().front(), 1u);
  ASSERT_TRUE(settle(p, frames));
  EXPECT_EQ(seen.shown, std::vector<std::size_t>{1});
  EXPECT_EQ(p.step(), 1u);
  EXPECT_EQ(p.position(), 1u);

  p.scriptStep(2);
  ASSERT_TRUE(settle(p, frames));
  ASSERT_EQ(seen.failed.size(), 1u);
  EXPECT_EQ(seen.failed[0].rfind("step 2: ", 0), 0u) << seen.failed[0];
  EXPECT_EQ(p.step(), 1u);  // the step on screen stays
}
