#pragma once
// Scratch files for tests: a fresh folder per test under PTVR_TEST_OUTPUT/<area>, and a
// helper that writes a file's bytes. Header-only; every test target defines
// PTVR_TEST_OUTPUT (tests/CMakeLists.txt, ptvr_add_test).
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace ptvr::test {

// PTVR_TEST_OUTPUT/<area>/<suite>.<test>, emptied.
inline std::filesystem::path scratchDirFor(const std::string& area) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::path(PTVR_TEST_OUTPUT) / area /
                   (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes `text` byte for byte; returns the path as a string.
inline std::string writeFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path.string();
}

}  // namespace ptvr::test
