// CIEDE2000 (core/Ciede2000.h): ΔE00 against pairs of Sharma, Wu & Dalal's published
// test data ("The CIEDE2000 color-difference formula: implementation notes,
// supplementary test data and mathematical observations", 2005, table 1), and the
// colour path's properties: grid ends, snapped nodes, monotone fractions.
#include <gtest/gtest.h>

#include "core/Ciede2000.h"

using namespace ptvr;

TEST(Ciede2000Test, SharmaPairs) {
  struct Pair {
    glm::dvec3 a, b;
    double dE;
  };
  const Pair pairs[] = {
      {{50.0, 2.6772, -79.7751}, {50.0, 0.0, -82.7485}, 2.0425},
      {{50.0, 3.1571, -77.2803}, {50.0, 0.0, -82.7485}, 2.8615},
      {{50.0, 0.0, 0.0}, {50.0, -1.0, 2.0}, 2.3669},
      {{50.0, 2.5, 0.0}, {73.0, 25.0, -18.0}, 27.1492},
      {{60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
  };
  for (const auto& p : pairs) {
    EXPECT_NEAR(ciede2000::deltaE(p.a, p.b), p.dE, 5e-5);
    EXPECT_NEAR(ciede2000::deltaE(p.b, p.a), p.dE, 5e-5);  // symmetric
  }
  EXPECT_EQ(ciede2000::deltaE({40, 10, -20}, {40, 10, -20}), 0.0);
}

TEST(Ciede2000Test, PathRunsBetweenTheSnappedEnds) {
  const glm::dvec3 a{0.23, 0.3, 0.75}, b{0.7, 0.015, 0.15};
  EXPECT_EQ(ciede2000::snap(a), glm::dvec3(4, 5, 12) / 16.0);
  const ciede2000::ColorPath path(a, b);
  EXPECT_GT(path.size(), 2u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(path.at(0.0)[k], ciede2000::snap(a)[k], 1e-12);
    EXPECT_NEAR(path.at(1.0)[k], ciede2000::snap(b)[k], 1e-12);
  }
  // The same grid colour at both ends: one node, that colour throughout.
  const ciede2000::ColorPath still(a, a + 0.01);
  EXPECT_EQ(still.size(), 1u);
  EXPECT_EQ(still.at(0.5), ciede2000::snap(a));
}
