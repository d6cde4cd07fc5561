#pragma once
// Helpers for the io tests: the shared real meshes and scratch files.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../common/Scratch.h"
#include "core/Error.h"
#include "core/TetMesh.h"
#include "io/MeshReader.h"

namespace ptvr::test {

// Path of a file in the team's shared mesh folder, or "" when it is absent.
inline std::string sharedMesh(const std::string& relative) {
  const std::filesystem::path p = std::filesystem::path(PTVR_SHARED_MESHES) / relative;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

// A fresh folder for this test's files under PTVR_TEST_OUTPUT/io.
inline std::filesystem::path scratchDir() { return scratchDirFor("io"); }

// Runs f and returns the seconds it took.
template <class F>
double timed(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// readMesh with ReadOptions::firstArrayOnly (no --array: only the array that is mapped).
inline TetMesh readFirstArrayOnly(const std::string& path) {
  ReadOptions o;
  o.firstArrayOnly = true;
  return readMesh(path, o);
}

// The mesh holds exactly one point array, `name`, with these values.
inline void expectOnlyArray(const TetMesh& m, const std::string& name,
                            const std::vector<float>& values) {
  ASSERT_EQ(m.arrays.size(), 1u) << m.sourcePath;
  EXPECT_EQ(m.arrays[0].name, name) << m.sourcePath;
  EXPECT_EQ(m.arrays[0].values, values) << m.sourcePath;
}

// The message of the ptvr::Error that f throws, or "(no error)".
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace ptvr::test

// Skips the test with a clear message when the shared meshes are not checked out.
#define PTVR_REQUIRE_SHARED(var, relative)                                                   \
  const std::string var = ::ptvr::test::sharedMesh(relative);                               \
  if (var.empty())                                                                           \
  GTEST_SKIP() << "shared mesh " << (relative) << " not found under " PTVR_SHARED_MESHES    \
               << " (set -DPTVR_SHARED_MESHES=...)"

// Expects `statement` to throw ptvr::Error whose message contains every given substring.
#define EXPECT_ERROR_WITH(statement, ...)                                                    \
  do {                                                                                       \
    try {                                                                                    \
      statement;                                                                             \
      ADD_FAILURE() << "expected ptvr::Error from " #statement;                              \
    } catch (const ::ptvr::Error& e) {                                                       \
      for (const std::string& part : std::initializer_list<std::string>{__VA_ARGS__})                                        \
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos)                       \
            << "message: " << e.what() << "\n  lacks: " << part;                             \
    }                                                                                        \
  } while (0)
