// TransferFunction: evaluation against hand values, VTK's exact curves, and the nodes of
// VTK's functions resampled into linear pieces (fromVtkNodes) against those curves. The
// ParaView preset files are tests/io/TransferFunctionFileTest.cpp. Reference
// numbers marked "VTK 9.1" were printed by vtkColorTransferFunction::GetColor and
// vtkPiecewiseFunction::GetValue for the same nodes.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../common/ColorChecks.h"
#include "../common/ErrorChecks.h"
#include "core/Error.h"
#include "core/TransferFunction.h"

using namespace ptvr;
using CS = TransferFunction::ColorSpace;

namespace {

using test::expectError;
using test::expectRgb;

}  // namespace

TEST(TransferFunctionTest, LinearAndClamped) {
  const TransferFunction tf({{1.0, {0, 0, 0}, 0.0}, {3.0, {1, 0.5, 0}, 2.0}});
  EXPECT_EQ(tf.lo(), 1.0);
  EXPECT_EQ(tf.hi(), 3.0);
  const glm::dvec4 mid = tf.evaluate(2.0);
  EXPECT_DOUBLE_EQ(mid.r, 0.5);
  EXPECT_DOUBLE_EQ(mid.g, 0.25);
  EXPECT_DOUBLE_EQ(mid.b, 0.0);
  EXPECT_DOUBLE_EQ(mid.a, 1.0);
  EXPECT_DOUBLE_EQ(tf.evaluate(1.5).a, 0.5);
  EXPECT_EQ(tf.evaluate(-10.0), glm::dvec4(0, 0, 0, 0));  // clamped below
  EXPECT_EQ(tf.evaluate(10.0), glm::dvec4(1, 0.5, 0, 2));  // clamped above
  EXPECT_EQ(tf.evaluate(3.0), glm::dvec4(1, 0.5, 0, 2));
  EXPECT_DOUBLE_EQ(tf.attenuation(2.0), 1.0);
}

TEST(TransferFunctionTest, UnsortedNodesAndSteps) {
  // Given out of order; the two nodes at x = 2 keep their order: a step up to 1.
  const TransferFunction tf({{4.0, {1, 1, 1}, 1.0},
                             {2.0, {0, 0, 0}, 0.2},
                             {0.0, {0, 0, 0}, 0.0},
                             {2.0, {1, 1, 1}, 1.0}});
  ASSERT_EQ(tf.nodes().size(), 4u);
  EXPECT_EQ(tf.nodes()[0].x, 0.0);
  EXPECT_EQ(tf.nodes()[1].opacity, 0.2);
  EXPECT_EQ(tf.nodes()[2].opacity, 1.0);
  EXPECT_DOUBLE_EQ(tf.evaluate(1.0).a, 0.1);
  EXPECT_DOUBLE_EQ(tf.evaluate(std::nextafter(2.0, 0.0)).a, 0.2 * std::nextafter(2.0, 0.0) / 2);
  EXPECT_EQ(tf.evaluate(2.0).a, 1.0);  // the right node wins at the step
  EXPECT_EQ(tf.evaluate(3.0).a, 1.0);
  // A single node is a constant.
  const TransferFunction one({{5.0, {0.2, 0.4, 0.6}, 0.7}});
  EXPECT_EQ(one.evaluate(-1.0), glm::dvec4(0.2, 0.4, 0.6, 0.7));
  EXPECT_EQ(one.evaluate(9.0), glm::dvec4(0.2, 0.4, 0.6, 0.7));
  // Default-constructed: no nodes, evaluates to zero.
  EXPECT_EQ(TransferFunction().evaluate(1.0), glm::dvec4(0.0));
}

TEST(TransferFunctionTest, ConstructorValidates) {
  using N = TransferFunction::Node;
  expectError([] { TransferFunction(std::vector<N>{}); }, {"no nodes"});
  expectError([] { TransferFunction({{0, {0, 0, 0}, 0}, {1, {0, 0, 0}, -0.5}}); },
              {"node 1", "opacity"});
  expectError([] { TransferFunction({{0, {0, 1.5, 0}, 0}}); }, {"node 0", "colour", "[0,1]"});
  expectError([] { TransferFunction({{0, {0, 0, 0}, 0}, {std::nan(""), {0, 0, 0}, 0}}); },
              {"node 1", "not finite"});
  expectError([] { TransferFunction({{0, {0, 0, 0}, 0}}, 0.0); }, {"unit distance"});
}

TEST(TransferFunctionTest, UnitDistance) {
  TransferFunction tf({{0, {1, 1, 1}, 0.5}});
  tf.setUnitDistance(0.25);
  EXPECT_EQ(tf.unitDistance(), 0.25);
  EXPECT_DOUBLE_EQ(tf.attenuation(0.0), 2.0);
  expectError([&] { tf.setUnitDistance(0.0); }, {"unit distance"});
  expectError([&] { tf.setUnitDistance(-1.0); }, {"unit distance"});
  expectError([&] { tf.setUnitDistance(INFINITY); }, {"unit distance"});
  EXPECT_EQ(tf.unitDistance(), 0.25);
}

TEST(TransferFunctionTest, Rescale) {
  TransferFunction tf({{0, {0, 0, 0}, 0}, {0.25, {0, 0, 0}, 1}, {1, {1, 1, 1}, 0}});
  tf.rescale(10, 30);
  EXPECT_EQ(tf.lo(), 10.0);
  EXPECT_EQ(tf.hi(), 30.0);
  EXPECT_DOUBLE_EQ(tf.nodes()[1].x, 15.0);
  EXPECT_DOUBLE_EQ(tf.evaluate(12.5).a, 0.5);
  tf.rescale(-1, -1);  // collapses to a step at -1
  EXPECT_EQ(tf.lo(), -1.0);
  EXPECT_EQ(tf.hi(), -1.0);
  EXPECT_EQ(tf.evaluate(-1.0).a, 0.0);  // the last node wins
  EXPECT_EQ(tf.evaluate(-2.0).a, 0.0);
  tf.rescale(2, 4);  // from a single value: every node to the middle
  EXPECT_EQ(tf.lo(), 3.0);
  EXPECT_EQ(tf.hi(), 3.0);
  expectError([&] { tf.rescale(2, 1); }, {"rescale"});
  expectError([&] { tf.rescale(0, NAN); }, {"rescale"});
}



TEST(TransferFunctionTest, ExactCurvesMatchVtk) {
  // Cool to Warm, first and second piece (VTK 9.1, Diverging).
  const glm::dvec3 blue{0.23137254902, 0.298039215686, 0.752941176471};
  const glm::dvec3 grey{0.865, 0.865, 0.865};
  const glm::dvec3 red{0.705882352941, 0.0156862745098, 0.149019607843};
  struct Ref {
    double x, r, g, b;
  };
  const Ref div[] = {{0.05, 0.290071861, 0.384648680, 0.827420143},
                     {0.25, 0.553524281, 0.688407392, 0.994915114},
                     {0.45, 0.812703867, 0.854155969, 0.919695035},
                     {0.55, 0.914135503, 0.836315145, 0.793055421},
                     {0.75, 0.958278757, 0.602920918, 0.481726947},
                     {0.95, 0.779138654, 0.210043111, 0.204745041}};
  for (const auto& r : div) {
    const glm::dvec3 c = r.x < 0.5 ? TransferFunction::interpolateColor(CS::Diverging, blue, grey, r.x / 0.5)
                                   : TransferFunction::interpolateColor(CS::Diverging, grey, red, (r.x - 0.5) / 0.5);
    expectRgb(glm::dvec4(c, 0), r.r, r.g, r.b, 1e-8, r.x);
  }
  // Two saturated ends: white gets inserted in the middle.
  const Ref div2[] = {{0.1, 0.344777914, 0.469439934, 0.886921657},
                      {0.5, 0.865395197, 0.865410210, 0.865395561},
                      {0.7, 0.964894099, 0.675833048, 0.555742406}};
  for (const auto& r : div2) {
    const glm::dvec3 c =
        TransferFunction::interpolateColor(CS::Diverging, {0.23, 0.3, 0.75}, {0.7, 0.015, 0.15}, r.x);
    expectRgb(glm::dvec4(c, 0), r.r, r.g, r.b, 1e-8, r.x);
  }
  const Ref lab[] = {{0.1, 0.394905640, 0.160630476, 0.935306268},
                     {0.5, 0.791278076, 0.542600902, 0.665465863},
                     {0.9, 0.970807132, 0.907302014, 0.291676564},
                     {1.0, 0.999969121, 1.000000000, 0.000158912}};
  for (const auto& r : lab) {
    const glm::dvec3 c = TransferFunction::interpolateColor(CS::Lab, {0, 0, 1}, {1, 1, 0}, r.x);
    expectRgb(glm::dvec4(c, 0), r.r, r.g, r.b, 1e-8, r.x);
  }
  const Ref hsv[] = {{0.1, 1, 0, 0.12}, {0.5, 1, 0, 0.6}, {0.9, 0.92, 0, 1}};
  for (const auto& r : hsv) {
    const glm::dvec3 c = TransferFunction::interpolateColor(CS::HSVWrap, {1, 0, 0}, {0.8, 0, 1}, r.x);
    expectRgb(glm::dvec4(c, 0), r.r, r.g, r.b, 1e-9, r.x);
  }
  // vtkPiecewiseFunction with nodes (x, y, midpoint, sharpness) = (0, .1, .3, .4),
  // (1, .9, .7, 0), (2, .2, .5, .995), (3, .6, .5, 0).
  struct PRef {
    double x, y;
  };
  const PRef pwf[] = {{0.1, 0.100991713}, {0.2, 0.135584213}, {0.3, 0.5}, {0.4, 0.745509529},
                      {0.6, 0.884504711}, {0.9, 0.899985719}, {1.3, 0.75}, {1.8, 0.433333333},
                      {2.4, 0.2},         {2.5, 0.6},         {2.9, 0.6}};
  const double nodes[4][4] = {{0, .1, .3, .4}, {1, .9, .7, 0}, {2, .2, .5, .995}, {3, .6, .5, 0}};
  for (const auto& r : pwf) {
    const int k = int(r.x);
    const double y = TransferFunction::shapeOpacity(nodes[k][1], nodes[k + 1][1], nodes[k][2],
                                                    nodes[k][3], r.x - k);
    EXPECT_NEAR(y, r.y, 1e-9) << "x = " << r.x;
  }
}

// fromVtkNodes without a file: the pieces VTK draws linearly stay as given, and merge.
TEST(TransferFunctionTest, VtkNodesLinearPiecesMerge) {
  const TransferFunction tf = TransferFunction::fromVtkNodes(
      CS::RGB, {{0, {0, 0, 0}}, {4, {1, 1, 1}}}, {{1, 0, 0.5, 0}, {3, 1, 0.5, 0}});
  EXPECT_EQ(tf.resampledPieces(), 0u);
  ASSERT_EQ(tf.nodes().size(), 4u);
  EXPECT_EQ(tf.nodes()[1].x, 1.0);
  EXPECT_DOUBLE_EQ(tf.nodes()[1].rgb.r, 0.25);
  EXPECT_EQ(tf.nodes()[0].opacity, 0.0);
  EXPECT_EQ(tf.nodes()[3].opacity, 1.0);
  EXPECT_DOUBLE_EQ(tf.evaluate(2).a, 0.5);
  EXPECT_DOUBLE_EQ(tf.evaluate(2).g, 0.5);
  // A step: two nodes at one x, the later one holds from x on.
  const TransferFunction step = TransferFunction::fromVtkNodes(
      CS::RGB, {{0, {1, 0, 0}}, {1, {1, 0, 0}}, {1, {0, 0, 1}}, {2, {0, 0, 1}}}, {{0, 1}});
  expectRgb(step.evaluate(0.99), 1, 0, 0, 0, 0.99);
  expectRgb(step.evaluate(1), 0, 0, 1, 0, 1);
  expectError([] { TransferFunction::fromVtkNodes(CS::RGB, {}, {{0, 1}}); }, {"fromVtkNodes"});
  expectError([] { TransferFunction::fromVtkNodes(CS::RGB, {{0, {1, 1, 1}}}, {}); }, {"fromVtkNodes"});
}

// fromVtkNodes on the curves VTK does not draw linearly: every colour space and opacity
// shape within kResampleTolerance of the exact curve (ExactCurvesMatchVtk checks those
// against VTK itself).
TEST(TransferFunctionTest, VtkNodesResampledWithinTolerance) {
  const glm::dvec3 blue{0.23137254902, 0.298039215686, 0.752941176471};
  const glm::dvec3 grey{0.865, 0.865, 0.865};
  const glm::dvec3 red{0.705882352941, 0.0156862745098, 0.149019607843};
  for (CS cs : {CS::Diverging, CS::Lab, CS::HSV}) {
    SCOPED_TRACE(int(cs));
    const TransferFunction tf =
        TransferFunction::fromVtkNodes(cs, {{0, blue}, {0.5, grey}, {1, red}}, {{0, 0}, {1, 1}});
    EXPECT_GT(tf.resampledPieces(), 0u);
    double worst = 0;
    for (int i = 0; i <= 4000; ++i) {
      const double x = i / 4000.0;
      const glm::dvec3 e = x < 0.5 ? TransferFunction::interpolateColor(cs, blue, grey, x / 0.5)
                                   : TransferFunction::interpolateColor(cs, grey, red, (x - 0.5) / 0.5);
      const glm::dvec3 g(tf.evaluate(x));
      worst = std::max({worst, std::abs(g.r - e.r), std::abs(g.g - e.g), std::abs(g.b - e.b)});
      EXPECT_NEAR(tf.evaluate(x).a, x, 1e-12);
    }
    EXPECT_LT(worst, TransferFunction::kResampleTolerance);
  }
  // Step: the right node's colour right after the left node.
  const TransferFunction step =
      TransferFunction::fromVtkNodes(CS::Step, {{0, {1, 0, 0}}, {1, {0, 0, 1}}}, {{0, 1}});
  expectRgb(step.evaluate(-1), 1, 0, 0, 0, -1);
  expectRgb(step.evaluate(0.1), 0, 0, 1, 0, 0.1);
  // Opacity: sharpness 0 with midpoint 0.25 is two linear pieces (one node added),
  // sharpness 1 a step at the midpoint, in between the Hermite curve.
  const TransferFunction two =
      TransferFunction::fromVtkNodes(CS::RGB, {{0, {1, 1, 1}}}, {{0, 0, 0.25, 0}, {1, 1}});
  EXPECT_EQ(two.resampledPieces(), 1u);
  EXPECT_DOUBLE_EQ(two.evaluate(0.25).a, 0.5);
  EXPECT_DOUBLE_EQ(two.evaluate(0.625).a, 0.75);
  const TransferFunction sharp =
      TransferFunction::fromVtkNodes(CS::RGB, {{0, {1, 1, 1}}}, {{0, 0.2, 0.6, 1}, {1, 0.8}});
  EXPECT_EQ(sharp.evaluate(0.59).a, 0.2);
  EXPECT_EQ(sharp.evaluate(0.6).a, 0.8);
  const double nodes[4][4] = {{0, .1, .3, .4}, {1, .9, .7, 0}, {2, .2, .5, .995}, {3, .6, .5, 0}};
  std::vector<TransferFunction::OpacityNode> opacity;
  for (const auto& n : nodes) opacity.push_back({n[0], n[1], n[2], n[3]});
  const TransferFunction curve = TransferFunction::fromVtkNodes(CS::RGB, {{0, {1, 1, 1}}}, opacity);
  EXPECT_GT(curve.resampledPieces(), 3u);
  double worst = 0;
  for (int i = 0; i <= 3000; ++i) {
    const double x = 3.0 * i / 3000;
    const int k = std::min(int(x), 2);
    const double exact = TransferFunction::shapeOpacity(nodes[k][1], nodes[k + 1][1], nodes[k][2],
                                                        nodes[k][3], x - k);
    worst = std::max(worst, std::abs(curve.evaluate(x).a - exact));
  }
  EXPECT_LT(worst, TransferFunction::kResampleTolerance);
}
