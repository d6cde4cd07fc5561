#include <gtest/gtest.h>

#include <set>

#include "bench/Modes.h"
#include "core/Error.h"
#include "render/Renderer.h"
#include "renderers/Builtin.h"
#include "sort/Sorter.h"
#include "sort/gl/GlSorters.h"

using namespace ptvr;
using namespace ptvr::bench;

namespace {
// The modes come from what the renderers declare when they register.
const bool kRegistered = (registerBuiltinRenderers(), registerGlSorters(), true);
}  // namespace

TEST(BenchModesTest, SorterRendererModesAreTheCrossProductOfSortersAndParameters) {
  const auto offered = rendererModes("hapt");
  ASSERT_TRUE(offered.usesSorter);
  std::size_t combinations = sorterNames().size();
  for (const auto& p : offered.params) combinations *= p.values.size();
  RendererOptions base;
  base.backend = "osmesa";
  const auto modes = benchModes("hapt", base);
  ASSERT_EQ(modes.size(), combinations);
  std::set<std::string> names;
  for (const auto& m : modes) {
    EXPECT_EQ(m.renderer, "hapt");
    EXPECT_EQ(m.options.backend, "osmesa");
    EXPECT_FALSE(m.options.sorter.empty());
    EXPECT_EQ(m.options.params.size(), offered.params.size());
    EXPECT_EQ(m.name.rfind("hapt/" + m.options.sorter + "/", 0), 0u) << m.name;
    names.insert(m.name);
  }
  EXPECT_EQ(names.size(), modes.size());  // names are unique
}

TEST(BenchModesTest, ReferenceIsOneModeAndNotPartOfTheSuite) {
  const auto ref = benchModes("reference");
  ASSERT_EQ(ref.size(), 1u);
  EXPECT_EQ(ref[0].name, "reference");
  for (const auto& m : allBenchModes()) EXPECT_NE(m.renderer, "reference");
}

TEST(BenchModesTest, PatternsAreCommaSeparatedGlobsOverTheWholeName) {
  EXPECT_TRUE(matchesPattern("hapt/radix/interp=exact", ""));
  EXPECT_TRUE(matchesPattern("hapt/radix/interp=exact", "*"));
  EXPECT_TRUE(matchesPattern("hapt/radix/interp=exact", "hapt/radix/*"));
  EXPECT_TRUE(matchesPattern("hapt/radix/interp=exact", "x,*interp=exact"));
  EXPECT_FALSE(matchesPattern("hapt/radix/interp=exact", "radix"));
  EXPECT_FALSE(matchesPattern("hapt/radix/interp=exact", "hapt/std/*"));
}

TEST(BenchModesTest, SelectingReferenceAddsTheCheckModeAndNoMatchIsAnError) {
  const auto sel = selectModes("reference");
  ASSERT_GE(sel.size(), 1u);
  EXPECT_EQ(sel[0].renderer, "reference");
  try {
    selectModes("no-such-mode*");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--modes: 'no-such-mode*' matches no mode"),
              std::string::npos);
  }
}
