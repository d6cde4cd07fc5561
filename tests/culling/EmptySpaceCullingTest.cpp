// intervalHasOpacity against brute force: TransferFunction::evaluate sampled densely over
// the interval, plus just left and right of every node inside it (a linear piece is
// positive somewhere iff one of its end limits is, so these samples decide exactly).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "culling/EmptySpaceCulling.h"

namespace ptvr {
namespace {

bool bruteForceHasOpacity(const TransferFunction& tf, float lo, float hi) {
  const double a = lo, b = hi;
  auto positive = [&](double s) { return s >= a && s <= b && tf.evaluate(s).a > 0; };
  if (positive(a) || positive(b)) return true;
  constexpr int kSamples = 256;
  for (int i = 1; i < kSamples; ++i)
    if (positive(a + (b - a) * double(i) / kSamples)) return true;
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& n : tf.nodes())
    if (positive(n.x) || positive(std::nextafter(n.x, -inf)) || positive(std::nextafter(n.x, inf)))
      return true;
  return false;
}

// Node x values on a coarse grid of eighths (exact in float and double) so that steps
// (equal x) and intervals ending exactly on a node are common; half the opacities are zero.
TransferFunction randomTf(std::mt19937& rng) {
  std::uniform_int_distribution<int> count(1, 7), grid(0, 8), coin(0, 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<TransferFunction::Node> nodes;
  const int n = count(rng);
  for (int i = 0; i < n; ++i)
    nodes.push_back({0.125 * grid(rng), glm::dvec3(u(rng)), coin(rng) ? 0.0 : u(rng) + 0.01});
  return TransferFunction(nodes, 0.5 + u(rng));
}

float randomEnd(std::mt19937& rng) {
  std::uniform_int_distribution<int> kind(0, 2), grid(-3, 11);
  std::uniform_real_distribution<double> u(-0.4, 1.4);
  // on a node's grid value, or anywhere (also outside the nodes' range)
  return kind(rng) == 0 ? float(u(rng)) : float(0.125 * grid(rng));
}

TEST(EmptySpaceCullingTest, MatchesBruteForceOnRandomFunctions) {
  std::mt19937 rng(12345);
  int positives = 0, zeroWidth = 0, checked = 0;
  for (int f = 0; f < 400; ++f) {
    const TransferFunction tf = randomTf(rng);
    for (int k = 0; k < 50; ++k) {
      float lo = randomEnd(rng), hi = randomEnd(rng);
      if (k % 5 == 0) hi = lo;  // zero-width: a cell with one scalar value
      if (lo > hi) std::swap(lo, hi);
      const bool want = bruteForceHasOpacity(tf, lo, hi);
      ASSERT_EQ(intervalHasOpacity(tf, lo, hi), want)
          << "function " << f << " interval [" << lo << ", " << hi << "]";
      positives += want;
      zeroWidth += lo == hi;
      ++checked;
    }
  }
  // Both answers are common, so the comparison means something.
  EXPECT_GT(positives, checked / 5);
  EXPECT_LT(positives, checked * 4 / 5);
  EXPECT_GT(zeroWidth, checked / 10);
}

TEST(EmptySpaceCullingTest, StepsAndClampedEnds) {
  // 0 up to 1, a step to 2 at x = 1, back to 0 by x = 2 and a step down to 0 at 3 from 1.
  const TransferFunction tf({{0, glm::dvec3(1), 0.0},
                             {1, glm::dvec3(1), 0.0},
                             {1, glm::dvec3(1), 2.0},
                             {2, glm::dvec3(1), 0.0},
                             {3, glm::dvec3(1), 0.0},
                             {3, glm::dvec3(1), 1.0}});
  EXPECT_FALSE(intervalHasOpacity(tf, 0.f, 0.99f));
  EXPECT_TRUE(intervalHasOpacity(tf, 0.f, 1.f));     // the step's later node holds at 1
  EXPECT_TRUE(intervalHasOpacity(tf, 1.f, 1.f));
  EXPECT_FALSE(intervalHasOpacity(tf, 2.f, 2.99f));  // the left limit at 2 is 0
  EXPECT_TRUE(intervalHasOpacity(tf, 1.5f, 2.f));
  EXPECT_TRUE(intervalHasOpacity(tf, 2.5f, 3.f));    // at 3 the step up holds
  EXPECT_TRUE(intervalHasOpacity(tf, 5.f, 7.f));     // clamped to the last node: 1
  EXPECT_FALSE(intervalHasOpacity(tf, -7.f, -5.f));  // clamped to the first node: 0
  EXPECT_FALSE(intervalHasOpacity(TransferFunction{}, -1.f, 1.f));
  // A middle node of a triple step holds nowhere.
  const TransferFunction triple({{0, glm::dvec3(1), 0.0},
                                 {1, glm::dvec3(1), 0.0},
                                 {1, glm::dvec3(1), 5.0},
                                 {1, glm::dvec3(1), 0.0},
                                 {2, glm::dvec3(1), 0.0}});
  EXPECT_FALSE(intervalHasOpacity(triple, 0.f, 2.f));
  // NaN or reversed ends are never culled.
  EXPECT_TRUE(intervalHasOpacity(tf, std::nanf(""), 0.5f));
  EXPECT_TRUE(intervalHasOpacity(tf, 0.5f, 0.2f));
}

TEST(EmptySpaceCullingTest, CellRangesAndVisibleCells) {
  TetMesh mesh;
  mesh.setWorldPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}});
  mesh.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  const std::vector<float> values = {0.f, 0.2f, 0.1f, 0.3f, 0.9f};
  const auto ranges = cellScalarRanges(mesh, values);
  ASSERT_EQ(ranges.size(), 2u);
  EXPECT_EQ(ranges[0].lo, 0.f);
  EXPECT_EQ(ranges[0].hi, 0.3f);
  EXPECT_EQ(ranges[1].lo, 0.1f);
  EXPECT_EQ(ranges[1].hi, 0.9f);
  const TransferFunction peak({{0, glm::dvec3(1), 0.0}, {0.5, glm::dvec3(1), 0.0},
                               {0.6, glm::dvec3(1), 1.0}, {0.7, glm::dvec3(1), 0.0}});
  EXPECT_EQ(visibleCells(peak, ranges), (std::vector<std::uint32_t>{1}));
  try {
    (void)cellScalarRanges(mesh, std::vector<float>{0.f, 1.f});
    FAIL() << "expected an Error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("cell 0 has vertex 2"), std::string::npos) << e.what();
  }
}

TEST(EmptySpaceCullingTest, OpacityCurveIgnoresColourAndUnitDistance) {
  const TransferFunction a({{0, glm::dvec3(0), 0.0}, {1, glm::dvec3(1), 1.0}}, 1.0);
  const TransferFunction b({{0, glm::dvec3(0.5), 0.0}, {1, glm::dvec3(0.2), 1.0}}, 3.0);
  const TransferFunction c({{0, glm::dvec3(0), 0.0}, {1, glm::dvec3(1), 0.5}}, 1.0);
  EXPECT_TRUE(sameOpacityCurve(a, b));
  EXPECT_FALSE(sameOpacityCurve(a, c));
}

// The closed interval test against a linear scan, values and ends on a grid of eighths so
// that values exactly at an end are common.
TEST(EmptySpaceCullingTest, IntervalHoldsIsoMatchesLinearScan) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> count(0, 5), grid(0, 8);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<float> iso(std::size_t(count(rng)));
    for (auto& v : iso) v = 0.125f * float(grid(rng));
    std::sort(iso.begin(), iso.end());
    float lo = 0.125f * float(grid(rng)), hi = 0.125f * float(grid(rng));
    if (lo > hi) std::swap(lo, hi);
    bool want = false;
    for (float v : iso) want = want || (lo <= v && v <= hi);
    ASSERT_EQ(intervalHoldsIso(iso, lo, hi), want) << trial << " [" << lo << ", " << hi << "]";
  }
  const std::vector<float> one = {0.5f};
  EXPECT_TRUE(intervalHoldsIso(one, 0.5f, 0.5f));  // a cell lying in the surface: kept
  EXPECT_TRUE(intervalHoldsIso(one, std::nanf(""), 1.f));
  EXPECT_FALSE(intervalHoldsIso({}, 0.f, 1.f));
}

// Iso-values keep transparent cells that hold them; without the volume only those stay.
TEST(EmptySpaceCullingTest, IsoValuesKeepTheirCells) {
  const std::vector<ScalarRange> ranges = {{0.f, 0.3f}, {0.1f, 0.9f}, {0.3f, 0.4f}, {0.6f, 0.8f}};
  const TransferFunction peak({{0, glm::dvec3(1), 0.0}, {0.5, glm::dvec3(1), 0.0},
                               {0.6, glm::dvec3(1), 1.0}, {0.7, glm::dvec3(1), 0.0}});
  const std::vector<float> none, iso = {0.3f};
  using Ids = std::vector<std::uint32_t>;
  EXPECT_EQ(visibleCells(peak, ranges, none, true), (Ids{1, 3}));
  EXPECT_EQ(visibleCells(peak, ranges, iso, true), (Ids{0, 1, 2, 3}));
  EXPECT_EQ(visibleCells(peak, ranges, iso, false), (Ids{0, 1, 2}));
  EXPECT_EQ(visibleCells(peak, ranges, none, false), Ids{});
  const std::vector<float> outside = {-1.f, 2.f};
  EXPECT_EQ(visibleCells(peak, ranges, outside, true), (Ids{1, 3}));
}

}  // namespace
}  // namespace ptvr
