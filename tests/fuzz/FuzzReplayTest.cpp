// Replays every file of the seed corpus (tests/fuzz/corpus/<target>/) and every crash the
// fuzzers found (tests/fuzz/crashes/<target>/) through the fuzz entry points, in the
// normal build (any compiler, no sanitizer needed): a crash once found stays fixed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "FuzzEntries.h"

namespace fs = std::filesystem;

namespace {

std::size_t replay(const ptvr::fuzz::Target& target, const fs::path& dir) {
  std::size_t n = 0;
  if (!fs::is_directory(dir)) return 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename().string().starts_with(".")) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(ptvr::fuzz::runOne(target, data)) << "only ptvr::Error may escape a parser";
    ++n;
  }
  return n;
}

TEST(FuzzReplayTest, CorpusAndCrashesRunCleanly) {
  const fs::path root = fs::path(PTVR_SOURCE_DIR) / "tests" / "fuzz";
  for (const auto& t : ptvr::fuzz::targets()) {
    SCOPED_TRACE(t.name);
    const std::size_t seeds = replay(t, root / "corpus" / t.name);
    replay(t, root / "crashes" / t.name);
    EXPECT_GT(seeds, 0u) << "no seed corpus for fuzz target " << t.name;
  }
}

}  // namespace
