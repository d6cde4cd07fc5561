// The half-open crossing rule and Blinn–Phong shading against hand-computed values (the
// --iso / --light text: tests/scene/IsoOptionTextTest.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "core/IsoSurface.h"

using namespace ptvr;

TEST(IsoCrossing, HalfOpenRule) {
  EXPECT_TRUE(isoCrossed(0, 1, 0.5));
  EXPECT_TRUE(isoCrossed(1, 0, 0.5));
  // a vertex exactly at the value: counted on the side where the value is the lower end
  EXPECT_FALSE(isoCrossed(0, 0.5, 0.5));
  EXPECT_TRUE(isoCrossed(0.5, 1, 0.5));
  EXPECT_TRUE(isoCrossed(1, 0.5, 0.5));   // descending onto the value: [0.5, 1) holds it
  EXPECT_FALSE(isoCrossed(0.5, 0, 0.5));  // and leaving it downward does not: one hit
  EXPECT_FALSE(isoCrossed(0.5, 0.5, 0.5));  // a cell lying in the surface
  EXPECT_FALSE(isoCrossed(0, 1, 2));
}

TEST(IsoShade, BlinnPhongHeadOn) {
  IsoSurface iso{0, {1, 0.5, 0.25}, 0.5};
  Light light;
  // normal, eye and light all along +z: diffuse 1, n·h = 1
  const glm::dvec4 c = shadeIsoSurface(iso, light, {0, 0, 2}, {0, 0, 1}, {0, 0, 5});
  const double k = light.ambient + light.diffuse;
  EXPECT_NEAR(c.r, (1.0 * k + light.specular) * 0.5, 1e-12);
  EXPECT_NEAR(c.g, (0.5 * k + light.specular) * 0.5, 1e-12);
  EXPECT_NEAR(c.a, 0.5, 1e-12);
  // two-sided: the opposite gradient shades the same
  const glm::dvec4 d = shadeIsoSurface(iso, light, {0, 0, -2}, {0, 0, 1}, {0, 0, 5});
  EXPECT_NEAR(glm::length(c - d), 0.0, 1e-12);
  // light behind the surface: ambient only, no specular
  const glm::dvec4 e = shadeIsoSurface(iso, light, {0, 0, 1}, {0, 0, 1}, {0, 0, -1});
  EXPECT_NEAR(e.r, 1.0 * light.ambient * 0.5, 1e-12);
  // a light exactly opposite the eye: no highlight, and no NaN
  const glm::dvec4 g = shadeIsoSurface(iso, light, {1, 0, 0}, {0, 0, 1}, {0, 0, -1});
  EXPECT_TRUE(std::isfinite(g.r) && std::isfinite(g.a));
  EXPECT_NEAR(g.r, 1.0 * light.ambient * 0.5, 1e-12);
  // zero gradient: the normal faces the viewer
  const glm::dvec4 f = shadeIsoSurface(iso, light, {0, 0, 0}, {0, 0, 1}, {0, 0, 1});
  EXPECT_NEAR(glm::length(c - f), 0.0, 1e-12);
}
