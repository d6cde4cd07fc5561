#pragma once
// The fuzz targets' entry points: bytes -> one of the parsers ptvr writes itself. The same
// functions serve libFuzzer (FuzzMain.cpp, clang, PTVR_FUZZ=ON) and the regression test
// that replays the seed corpus and every crash found (FuzzReplayTest.cpp, any compiler).
//
// Bad input is expected: a ptvr::Error is the right answer and is swallowed. Anything
// else (another exception, a crash, a sanitizer report, a hang) is a bug.
#include <string>
#include <string_view>
#include <vector>

namespace ptvr::fuzz {

struct Target {
  const char* name;  // also the folder under tests/fuzz/corpus and tests/fuzz/crashes
  const char* what;
  void (*run)(std::string_view data);
};

// off, ucd, tf, pvd, iso, scene.
const std::vector<Target>& targets();
const Target& target(const std::string& name);  // throws std::invalid_argument

// Runs `target` on `data`, swallowing ptvr::Error.
void runOne(const Target& target, std::string_view data);

}  // namespace ptvr::fuzz
