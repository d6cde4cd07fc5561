// HAPT's shader variants: the name, and the files and #defines each is built from (one
// geometry stage per interpolation mode since hapt.geom was split).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "hapt/HaptVariant.h"

namespace ptvr {
namespace {

bool defines(const ProgramDesc& desc, const std::string& define) {
  return std::find(desc.defines.begin(), desc.defines.end(), define) != desc.defines.end();
}

TEST(HaptVariantTest, EachInterpolationHasItsGeometryStage) {
  const SceneVariant plain{.nodeCount = 4};
  const ProgramDesc exact = haptProgramDesc(plain, {.interpolation = HaptInterpolation::Exact});
  EXPECT_EQ(exact.vertex, "hapt.vert");
  EXPECT_EQ(exact.geometry, "hapt_exact.geom");
  EXPECT_EQ(exact.fragment, "hapt.frag");
  EXPECT_TRUE(defines(exact, "HAPT_EXACT"));  // hapt.frag and the common part read it
  const ProgramDesc fan = haptProgramDesc(plain, {.interpolation = HaptInterpolation::Hapt});
  EXPECT_EQ(fan.geometry, "hapt_fan.geom");
  EXPECT_FALSE(defines(fan, "HAPT_EXACT"));
}

TEST(HaptVariantTest, TheNameSaysWhatIsCompiledIn) {
  const SceneVariant v{.nodeCount = 6, .isoCount = 2, .volume = false, .parallel = true, .unlit = true};
  const HaptConfig config{.interpolation = HaptInterpolation::Hapt,
                          .integration = HaptIntegration::Preint};
  EXPECT_EQ(variantKey(v, config), "6 hapt preint iso 2 unlit no-volume parallel");
  const ProgramDesc desc = haptProgramDesc(v, config);
  EXPECT_EQ(desc.label, "hapt [6 hapt preint iso 2 unlit no-volume parallel]");
  EXPECT_EQ(desc.defines,
            (std::vector<std::string>{"HAPT_NODE_COUNT 6", "HAPT_ISO_COUNT 2", "HAPT_NO_VOLUME",
                                      "HAPT_ORTHOGRAPHIC", "HAPT_ISO_UNLIT", "HAPT_PREINT_TABLE",
                                      "HAPT_PREINT_AXIS 2"}));
  EXPECT_EQ(variantKey({.nodeCount = 2}, {.integration = HaptIntegration::PsiTable,
                                          .constantFragment = true, .textureBuffers = true}),
            "2 exact table perspective constant-fragment texture-buffers");
}

}  // namespace
}  // namespace ptvr
