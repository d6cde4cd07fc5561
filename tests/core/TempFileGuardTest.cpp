// core/TempFileGuard.h: SIGINT/SIGTERM while an output's temporary is open removes the
// temporary and still kills the process with that signal.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "core/TempFileGuard.h"
#include "../common/Scratch.h"

namespace ptvr {
namespace {

void writeAndDie(const std::string& path, int sig) {
  std::ofstream(path) << "partial";
  const TempFileGuard guard(path);
  std::raise(sig);
}

TEST(TempFileGuardDeathTest, SignalRemovesTheTemporary) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const auto dir = test::scratchDirFor("core");
  for (int sig : {SIGINT, SIGTERM}) {
    const std::string path = (dir / ("out.png.tmp-" + std::to_string(sig) + ".png")).string();
    EXPECT_EXIT(writeAndDie(path, sig), ::testing::KilledBySignal(sig), "");
    EXPECT_FALSE(std::filesystem::exists(path)) << path;
  }
}

TEST(TempFileGuardTest, EndedGuardLeavesFilesAlone) {
  const auto dir = test::scratchDirFor("core");
  const std::string path = (dir / "kept.txt").string();
  { const TempFileGuard guard(path); }
  std::ofstream(path) << "kept";
  EXPECT_TRUE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace ptvr
