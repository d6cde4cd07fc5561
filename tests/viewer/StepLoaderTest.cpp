// The viewer's step loader: decodes what is wanted, in order, drops what no longer is,
// never makes take() wait, and hands failed steps out with their error.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "io/Series.h"
#include "ThreeStepSeries.h"
#include "viewer/StepLoader.h"

using namespace ptvr;
using namespace ptvr::viewer;

namespace {

std::string writePvd() { return test::writeThreeStepPvd("steploader"); }

// Polls until step k is ready (the loader's thread is working meanwhile).
bool waitReady(const StepLoader& loader, std::size_t k) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!loader.ready(k)) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

}  // namespace

TEST(StepLoader, DecodesWhatIsWantedAndHandsItOutOnce) {
  const Series series = Series::open(writePvd());
  ASSERT_EQ(series.size(), 3u);
  StepLoader loader(series);
  EXPECT_FALSE(loader.take(1));  // not wanted: nothing, at once
  loader.want({1, 0});
  ASSERT_TRUE(waitReady(loader, 1));
  ASSERT_TRUE(waitReady(loader, 0));
  EXPECT_EQ(loader.held(), 2u);
  auto item = loader.take(1);
  ASSERT_TRUE(item);
  EXPECT_EQ(item->step, 1u);
  ASSERT_TRUE(item->data);
  EXPECT_EQ(item->data->scalars.values.size(), series.base().vertexCount());
  EXPECT_GE(item->decodeSeconds, 0.0);
  EXPECT_FALSE(loader.take(1));  // taken: gone, and not decoded again
  EXPECT_EQ(loader.held(), 1u);
}

TEST(StepLoader, DropsStepsNoLongerWanted) {
  const Series series = Series::open(writePvd());
  StepLoader loader(series);
  loader.want({0});
  ASSERT_TRUE(waitReady(loader, 0));
  loader.want({1});
  EXPECT_FALSE(loader.ready(0));
  ASSERT_TRUE(waitReady(loader, 1));
  EXPECT_EQ(loader.held(), 1u);
}

TEST(StepLoader, AFailedStepComesOutWithItsError) {
  const Series series = Series::open(writePvd());
  StepLoader loader(series);
  loader.want({2, 0});
  ASSERT_TRUE(waitReady(loader, 2));
  const auto item = loader.take(2);
  ASSERT_TRUE(item);
  EXPECT_FALSE(item->data);
  EXPECT_NE(item->error.find("missing.vtu"), std::string::npos) << item->error;
  ASSERT_TRUE(waitReady(loader, 0));  // the loader carried on
}
