// --iso / --light text (scene/IsoOptionText.h): values, colours and opacities, the
// round trip through formatIsoSurfaces, messages naming the option and the item, and
// the light "none" that needs no normals.
#include <gtest/gtest.h>

#include <cmath>

#include "core/Error.h"
#include "core/IsoSurface.h"
#include "scene/IsoOptionText.h"

using namespace ptvr;

TEST(IsoSurfaceParse, ValuesColoursAndOpacities) {
  const auto s = parseIsoSurfaces("--iso", "0.5, 2:red, -1e3:#00ff80:0.25,7::0.5");
  ASSERT_EQ(s.size(), 4u);
  EXPECT_DOUBLE_EQ(s[0].value, 0.5);
  EXPECT_EQ(s[0].color, isoPaletteColor(0));
  EXPECT_DOUBLE_EQ(s[0].opacity, 1.0);
  EXPECT_EQ(s[1].color, glm::dvec3(1, 0, 0));
  EXPECT_DOUBLE_EQ(s[2].value, -1000.0);
  EXPECT_NEAR(s[2].color.g, 1.0, 1e-12);
  EXPECT_NEAR(s[2].color.b, 128.0 / 255.0, 1e-12);
  EXPECT_DOUBLE_EQ(s[2].opacity, 0.25);
  EXPECT_EQ(s[3].color, isoPaletteColor(3));
  EXPECT_DOUBLE_EQ(s[3].opacity, 0.5);
  EXPECT_TRUE(parseIsoSurfaces("--iso", "").empty());
}

TEST(IsoSurfaceParse, FormatRoundTrips) {
  const auto s = parseIsoSurfaces("--iso", "0.125:#102030:0.5,3");
  const auto t = parseIsoSurfaces("--iso", formatIsoSurfaces(s));
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t[0].value, 0.125);
  EXPECT_NEAR(t[0].color.r, 16.0 / 255.0, 1e-12);
  EXPECT_DOUBLE_EQ(t[0].opacity, 0.5);
  EXPECT_DOUBLE_EQ(t[1].value, 3.0);
}

TEST(IsoSurfaceParse, ErrorsNameOptionAndItem) {
  auto expectError = [](const std::string& text, const std::string& part) {
    try {
      parseIsoSurfaces("--iso", text);
      FAIL() << "no error for '" << text << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("--iso"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expectError("0.5,abc", "item 2");
  expectError("nan", "not a finite number");
  expectError("1:purpleish", "colour");
  expectError("1:red:2", "opacity");
  expectError("1:red:0.5:9", "value[:colour[:opacity]]");
  expectError("1,", "item 2");
}

TEST(LightParse, HeadlightPointAndMaterial) {
  EXPECT_TRUE(parseLight("--light", "headlight").headlight);
  const Light l = parseLight("--light", "1,2,3:0.1,0.6,0.2,16");
  EXPECT_FALSE(l.headlight);
  EXPECT_EQ(l.position, glm::dvec3(1, 2, 3));
  EXPECT_DOUBLE_EQ(l.ambient, 0.1);
  EXPECT_DOUBLE_EQ(l.shininess, 16);
  EXPECT_THROW(parseLight("--light", "1,2"), Error);
  EXPECT_THROW(parseLight("--light", "headlight:1,2,3"), Error);
  EXPECT_THROW(parseLight("--light", "headlight:1,2,3,-1"), Error);
}

// "none": the surfaces' own colour; no term needs a normal, so no gradients are needed.
TEST(LightParse, NoneIsAmbientOnlyAndNeedsNoNormals) {
  const Light none = parseLight("--light", "none");
  EXPECT_DOUBLE_EQ(none.ambient, 1.0);
  EXPECT_DOUBLE_EQ(none.diffuse, 0.0);
  EXPECT_DOUBLE_EQ(none.specular, 0.0);
  EXPECT_FALSE(none.needsNormals());
  EXPECT_TRUE(Light{}.needsNormals());
  EXPECT_FALSE(parseLight("--light", "1,2,3:0.4,0,0,8").needsNormals());
  EXPECT_TRUE(parseLight("--light", "headlight:0.4,0,1e-30,8").needsNormals());
  EXPECT_THROW(parseLight("--light", "none:1,0,0,1"), Error);
  // With diffuse and specular 0 the shading ignores the normal: colour·ambient.
  const IsoSurface iso{0.5, {0.2, 0.4, 0.8}, 0.5};
  for (glm::dvec3 g : {glm::dvec3(0), glm::dvec3(1, 0, 0), glm::dvec3(0, -3, 1)}) {
    const glm::dvec4 c = shadeIsoSurface(iso, none, g, {0, 0, 1}, {1, 1, 1});
    EXPECT_EQ(c, glm::dvec4(0.1, 0.2, 0.4, 0.5));
  }
}
