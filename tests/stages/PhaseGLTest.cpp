// timePhase: the work's result comes through, its time is added under the phase's name
// (once per name, summed when the name repeats), and a phase that throws adds nothing.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "../gl/GLTestFixture.h"
#include "stages/Phase.h"

namespace ptvr {
namespace {

using PhaseGLTest = BackendGLTest;

double phase(const FrameStats& stats, const std::string& name) {
  for (const auto& [n, s] : stats.phases)
    if (n == name) return s;
  return -1;
}

TEST_P(PhaseGLTest, NamesAndTimesThePhase) {
  FrameStats stats;
  const int value = timePhase(stats, "upload", [] { return 42; });
  EXPECT_EQ(value, 42);
  int runs = 0;
  timePhase(stats, "draw", [&] { ++runs; glFlush(); }, PhaseEnd::Finish);
  EXPECT_EQ(runs, 1);
  ASSERT_EQ(stats.phases.size(), 2u);
  EXPECT_EQ(stats.phases[0].first, "upload");
  EXPECT_EQ(stats.phases[1].first, "draw");
  EXPECT_GE(phase(stats, "upload"), 0.0);
  const double once = phase(stats, "draw");
  timePhase(stats, "draw", [] {});
  EXPECT_EQ(stats.phases.size(), 2u);
  EXPECT_GE(phase(stats, "draw"), once);
}

TEST_P(PhaseGLTest, ReferencesComeThroughAndNestedPhasesAreTheirOwn) {
  FrameStats stats;
  int x = 1;
  int& ref = timePhase(stats, "outer", [&]() -> int& {
    timePhase(stats, "inner", [] {});
    return x;
  });
  EXPECT_EQ(&ref, &x);
  ASSERT_EQ(stats.phases.size(), 2u);
  EXPECT_EQ(stats.phases[0].first, "inner");  // ends first
  EXPECT_GE(phase(stats, "outer"), phase(stats, "inner"));
}

TEST_P(PhaseGLTest, APhaseThatThrowsAddsNothing) {
  FrameStats stats;
  EXPECT_THROW(timePhase(stats, "sort", []() -> int { throw std::runtime_error("bad"); }),
               std::runtime_error);
  EXPECT_TRUE(stats.phases.empty());
}

PTVR_INSTANTIATE_BACKENDS(PhaseGLTest);

}  // namespace
}  // namespace ptvr
