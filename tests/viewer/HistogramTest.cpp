// The editor's histogram (viewer/Histogram.h): counts per bin, values outside the range
// left out, log heights, and no recount for an unchanged key.
#include <gtest/gtest.h>

#include "viewer/Histogram.h"

using namespace ptvr;
using namespace ptvr::viewer;

TEST(HistogramTest, CountsAndHeights) {
  TetMesh m;
  m.setWorldPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {2, 2, 2}});
  m.tets = {{0, 1, 2, 3}};
  m.arrays = {{"a", {0.f, 0.1f, 0.1f, 0.9f, 1.f, 5.f}}};
  Histogram h;
  const auto& c = h.update(m, 0, 0.0, 1.0, 4);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0], 3u);  // 0, 0.1, 0.1
  EXPECT_EQ(c[3], 2u);  // 0.9 and 1 (the top edge belongs to the last bin); 5 is outside
  EXPECT_EQ(h.peak(), 3u);
  EXPECT_FLOAT_EQ(h.heights(false)[3], 2.f / 3.f);
  EXPECT_FLOAT_EQ(h.heights(true)[3], float(std::log1p(2.0) / std::log1p(3.0)));
  // A new time step's values (revision) are counted again.
  m.arrays[0].values.assign(6, 0.5f);
  EXPECT_EQ(h.update(m, 0, 0.0, 1.0, 4)[2], 0u);  // same key: the old counts
  ++m.arrays[0].revision;
  EXPECT_EQ(h.update(m, 0, 0.0, 1.0, 4)[2], 6u);
}
