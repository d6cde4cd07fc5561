// The program cache: one program per variant, built on first use and then reused.
#include <gtest/gtest.h>

#include <string>

#include "../gl/GLTestFixture.h"
#include "core/Error.h"
#include "stages/ProgramCache.h"

namespace ptvr {
namespace {

using ProgramCacheGLTest = BackendGLTest;

ProgramDesc fill(std::vector<std::string> defines = {}) {
  return {.vertex = "test_fill.vert", .fragment = "test_fill.frag", .defines = std::move(defines)};
}

TEST_P(ProgramCacheGLTest, TheSameVariantIsTheSameProgram) {
  ProgramCache cache;
  int builds = 0;
  auto plain = [&] { ++builds; return fill(); };
  auto gradient = [&] { ++builds; return fill({"PTVR_TEST_GRADIENT"}); };
  const Program& a = cache.get("plain", plain);
  const Program& b = cache.get("plain", plain);
  EXPECT_EQ(&a, &b);
  EXPECT_EQ(a.id(), b.id());
  EXPECT_EQ(builds, 1);
  const Program& c = cache.get("gradient", gradient);
  EXPECT_NE(c.id(), a.id());
  EXPECT_EQ(c.name(), "test_fill.vert + test_fill.frag [PTVR_TEST_GRADIENT]");
  EXPECT_EQ(cache.get("plain", plain).id(), a.id());  // still there
  EXPECT_EQ(builds, 2);
  EXPECT_EQ(cache.size(), 2u);
}

TEST_P(ProgramCacheGLTest, ABuildErrorCachesNothing) {
  ProgramCache cache;
  EXPECT_THROW(cache.get("broken", [] { return fill({"PTVR_TEST_BROKEN 1"}); }), Error);
  EXPECT_EQ(cache.size(), 0u);
  EXPECT_NE(cache.get("broken", [] { return fill(); }).id(), 0u);  // tried again
}

PTVR_INSTANTIATE_BACKENDS(ProgramCacheGLTest);

}  // namespace
}  // namespace ptvr
