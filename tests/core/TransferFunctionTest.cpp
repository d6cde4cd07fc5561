// TransferFunction: evaluation against hand values, ParaView JSON parsing and its error
// messages, and the resampled non-linear curves against the exact ones. Reference
// numbers marked "VTK 9.1" were printed by vtkColorTransferFunction::GetColor and
// vtkPiecewiseFunction::GetValue for the same nodes.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/Error.h"
#include "core/TransferFunction.h"

using namespace ptvr;
using CS = TransferFunction::ColorSpace;

namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(PTVR_TEST_OUTPUT) / "core";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

// Expects an Error whose message contains every one of `parts`.
template <class F>
void expectError(F&& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no error thrown";
  } catch (const Error& e) {
    const std::string msg = e.what();
    for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  }
}

void expectRgb(const glm::dvec4& v, double r, double g, double b, double tol, double x) {
  EXPECT_NEAR(v.r, r, tol) << "x = " << x;
  EXPECT_NEAR(v.g, g, tol) << "x = " << x;
  EXPECT_NEAR(v.b, b, tol) << "x = " << x;
}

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

TEST(TransferFunctionTest, JsonObjectAndOneElementList) {
  const std::string body = R"({"Name": "two", "ColorSpace": "RGB",
      "RGBPoints": [0, 0, 0, 1,  10, 1, 0, 0],
      "Points": [0, 0, 0.5, 0,  10, 0.8, 0.5, 0]})";
  for (const std::string& text : {body, "[" + body + "]"}) {
    const std::string path = writeFile("two.json", text);
    const TransferFunction tf = TransferFunction::fromParaViewJson(path);
    EXPECT_EQ(tf.name, "two");
    EXPECT_EQ(tf.resampledPieces(), 0u);
    ASSERT_EQ(tf.nodes().size(), 2u);
    expectRgb(tf.evaluate(5), 0.5, 0, 0.5, 1e-15, 5);
    EXPECT_DOUBLE_EQ(tf.evaluate(5).a, 0.4);
  }
  // Colour and opacity breakpoints merge: every piece linear in both.
  const TransferFunction tf = TransferFunction::fromParaViewJsonText(
      R"({"RGBPoints": [0, 0, 0, 0,  4, 1, 1, 1], "Points": [1, 0, 0.5, 0,  3, 1, 0.5, 0]})", "mem");
  ASSERT_EQ(tf.nodes().size(), 4u);
  EXPECT_EQ(tf.nodes()[1].x, 1.0);
  EXPECT_DOUBLE_EQ(tf.nodes()[1].rgb.r, 0.25);
  EXPECT_EQ(tf.nodes()[0].opacity, 0.0);
  EXPECT_EQ(tf.nodes()[3].opacity, 1.0);
  EXPECT_DOUBLE_EQ(tf.evaluate(2).a, 0.5);
  EXPECT_DOUBLE_EQ(tf.evaluate(2).g, 0.5);
}

TEST(TransferFunctionTest, JsonPicksByNameAndDefaultsOpacity) {
  const std::string path = writeFile("list.json", R"([
    {"Name": "a", "RGBPoints": [0, 1, 0, 0, 1, 1, 0, 0]},
    {"Name": "b", "RGBPoints": [2, 0, 1, 0, 6, 0, 1, 0]}])");
  EXPECT_EQ(TransferFunction::fromParaViewJson(path).name, "a");
  const TransferFunction b = TransferFunction::fromParaViewJson(path, "b");
  EXPECT_EQ(b.name, "b");
  // No Points: ParaView's default ramp 0 -> 1 over the colour range.
  EXPECT_EQ(b.evaluate(2).a, 0.0);
  EXPECT_DOUBLE_EQ(b.evaluate(3).a, 0.25);
  EXPECT_EQ(b.evaluate(6).a, 1.0);
  expectError([&] { TransferFunction::fromParaViewJson(path, "c"); },
              {path, "Name 'c'", "'a', 'b'"});
}

TEST(TransferFunctionTest, BadFilesNameFileAndKey) {
  struct Case {
    const char* file;
    const char* text;
    std::vector<std::string> parts;
  };
  const std::vector<Case> cases = {
      {"odd.json", R"({"RGBPoints": [0, 0, 0, 0, 1, 1, 1]})",
       {"RGBPoints has 7 numbers, not a multiple of 4"}},
      {"oddpoints.json", R"({"RGBPoints": [0, 0, 0, 0], "Points": [0, 1, 0.5]})",
       {"Points has 3 numbers"}},
      {"syntax.json", R"({"RGBPoints": [0, 0, 0, 0,, ]})", {"not valid JSON at byte 27"}},
      {"nan.json", R"({"RGBPoints": [NaN, 0, 0, 0]})", {"not valid JSON at byte"}},
      {"inf.json", R"({"RGBPoints": [0, 0, 0, 0, 1e999, 1, 1, 1]})", {"not valid JSON", "1e999"}},
      {"text.json", R"({"RGBPoints": [0, "red", 0, 0]})", {"RGBPoints entry 1", "not a number"}},
      {"unsorted.json", R"({"RGBPoints": [0, 0, 0, 0, 2, 1, 1, 1, 1, 0, 0, 0]})",
       {"RGBPoints node 2", "x must not decrease"}},
      {"unsortedpoints.json", R"({"RGBPoints": [0, 0, 0, 0], "Points": [1, 0, 0.5, 0, 0, 1, 0.5, 0]})",
       {"Points node 1"}},
      {"colour.json", R"({"RGBPoints": [0, 0, 0, 0, 1, 1, 1.2, 1]})", {"RGBPoints node 1", "[0,1]"}},
      {"opacity.json", R"({"RGBPoints": [0, 0, 0, 0], "Points": [0, -1, 0.5, 0]})",
       {"Points node 0", "opacity"}},
      {"midpoint.json", R"({"RGBPoints": [0, 0, 0, 0], "Points": [0, 1, 1.5, 0]})",
       {"Points node 0", "midpoint"}},
      {"missing.json", R"({"Points": [0, 1, 0.5, 0]})", {"RGBPoints missing"}},
      {"space.json", R"({"ColorSpace": "XYZ", "RGBPoints": [0, 0, 0, 0]})",
       {"ColorSpace 'XYZ'", "Diverging"}},
      {"empty.json", R"({"RGBPoints": []})", {"RGBPoints is empty"}},
      {"number.json", R"(42)", {"expected a preset object"}},
      {"emptylist.json", R"([])", {"empty"}},
  };
  for (const auto& c : cases) {
    const std::string path = writeFile(c.file, c.text);
    auto parts = c.parts;
    parts.push_back("TransferFunction: " + path + ": ");
    SCOPED_TRACE(c.file);
    expectError([&] { TransferFunction::fromParaViewJson(path); }, parts);
  }
  expectError([] { TransferFunction::fromParaViewJson("/nonexistent/tf.json"); },
              {"/nonexistent/tf.json", "cannot open"});
}

// Hostile preset files (issue 7): other formats, truncation, wrong shapes, extreme
// numbers. Each is an Error naming the file; none crashes or yields NaN.
TEST(TransferFunctionTest, HostileFilesAreErrorsOrFinite) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> bad = {
      {std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16), {"not valid JSON"}},
      {R"({"RGBPoints": [0, 1, 0,)", {"not valid JSON", "line 1"}},
      {"", {"not valid JSON"}},
      {R"({"RGBPoints": {"x": 0}})", {"RGBPoints is not a list of numbers"}},
      {R"({"RGBPoints": [0, 0, 0, 0], "Points": "ramp"})", {"Points is not a list of numbers"}},
      {R"({"RGBPoints": [0, 0, 0, 0], "ColorSpace": 3})", {"ColorSpace is not a string"}},
      {R"([1, 2])", {"preset list entry 0 is not an object"}},
      {std::string(100000, '[') + std::string(100000, ']'), {"preset list entry 0 is not an object"}},
      {R"({"IndexedColors": [1, 0, 0]})", {"IndexedColors"}},
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    SCOPED_TRACE(i);
    auto parts = bad[i].second;
    parts.push_back("hostile.json");
    expectError([&] { TransferFunction::fromParaViewJsonText(bad[i].first, "hostile.json"); }, parts);
  }
  // x at the double limit: evaluate and rescale stay finite.
  TransferFunction tf = TransferFunction::fromParaViewJsonText(
      R"({"RGBPoints": [-1.7e308, 0, 0, 0, 1.7e308, 1, 1, 1]})", "huge.json");
  for (double s : {-1.7e308, -1e308, 0.0, 1e308, 1.7e308}) {
    const glm::dvec4 v = tf.evaluate(s);
    EXPECT_TRUE(std::isfinite(v.r) && std::isfinite(v.a)) << s;
  }
  EXPECT_NEAR(tf.evaluate(0.0).r, 0.5, 1e-12);
  tf.rescale(-1.7e308, 1.7e308);
  tf.rescale(0.0, 1.0);
  for (const auto& n : tf.nodes()) EXPECT_TRUE(std::isfinite(n.x));
  EXPECT_NEAR(tf.evaluate(0.5).r, 0.5, 1e-12);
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
    const glm::dvec3 c = TransferFunction::interpolateColor(CS::HSV, {1, 0, 0}, {0.8, 0, 1}, r.x);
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

TEST(TransferFunctionTest, DivergingResampledWithinTolerance) {
  const TransferFunction tf = TransferFunction::load("cool-warm");
  EXPECT_EQ(tf.name, "Cool to Warm");
  EXPECT_GT(tf.resampledPieces(), 0u);
  EXPECT_LT(tf.resampledPieces(), 200u);
  const glm::dvec3 blue{0.23137254902, 0.298039215686, 0.752941176471};
  const glm::dvec3 grey{0.865, 0.865, 0.865};
  const glm::dvec3 red{0.705882352941, 0.0156862745098, 0.149019607843};
  double worst = 0;
  const int n = 4000;
  for (int i = 0; i <= n; ++i) {
    const double x = double(i) / n;
    const glm::dvec3 exact = x < 0.5 ? TransferFunction::interpolateColor(CS::Diverging, blue, grey, x / 0.5)
                                     : TransferFunction::interpolateColor(CS::Diverging, grey, red, (x - 0.5) / 0.5);
    const glm::dvec3 got = glm::dvec3(tf.evaluate(x));
    worst = std::max({worst, std::abs(got.r - exact.r), std::abs(got.g - exact.g),
                      std::abs(got.b - exact.b)});
    // ParaView's default opacity ramp.
    EXPECT_NEAR(tf.evaluate(x).a, x, 1e-12);
  }
  EXPECT_LT(worst, TransferFunction::kResampleTolerance);
  // VTK 9.1 at the same x, within the tolerance (plus VTK's own Lab round-trip ~1e-5).
  EXPECT_NEAR(tf.evaluate(0.25).g, 0.688407392, 1.01e-3);
  EXPECT_NEAR(tf.evaluate(0.75).b, 0.481726947, 1.01e-3);
}

TEST(TransferFunctionTest, OtherColorSpacesResampled) {
  for (const char* space : {"HSV", "Lab", "CIELAB"}) {
    SCOPED_TRACE(space);
    const TransferFunction tf = TransferFunction::fromParaViewJsonText(
        std::string(R"({"ColorSpace": ")") + space + R"(", "RGBPoints": [0, 0, 0, 1, 2, 1, 1, 0]})", "mem");
    EXPECT_GT(tf.resampledPieces(), 0u);
    const CS cs = std::string(space) == "HSV" ? CS::HSV : CS::Lab;
    double worst = 0;
    for (int i = 0; i <= 2000; ++i) {
      const double x = 2.0 * i / 2000;
      const glm::dvec3 e = TransferFunction::interpolateColor(cs, {0, 0, 1}, {1, 1, 0}, x / 2);
      const glm::dvec3 g(tf.evaluate(x));
      worst = std::max({worst, std::abs(g.r - e.r), std::abs(g.g - e.g), std::abs(g.b - e.b)});
    }
    EXPECT_LT(worst, TransferFunction::kResampleTolerance);
  }
  // Step: the right node's colour right after each node (VTK 9.1: 0.1 is already blue).
  const TransferFunction step = TransferFunction::fromParaViewJsonText(
      R"({"ColorSpace": "Step", "RGBPoints": [0, 1, 0, 0, 1, 0, 0, 1]})", "mem");
  expectRgb(step.evaluate(-1), 1, 0, 0, 0, -1);
  expectRgb(step.evaluate(0.1), 0, 0, 1, 0, 0.1);
  expectRgb(step.evaluate(0.9), 0, 0, 1, 0, 0.9);
}

TEST(TransferFunctionTest, MidpointAndSharpnessShapes) {
  // Sharpness 0, midpoint 0.25: two linear pieces meeting at x = 0.25 with value 0.5.
  const TransferFunction two = TransferFunction::fromParaViewJsonText(
      R"({"RGBPoints": [0, 1, 1, 1, 1, 1, 1, 1], "Points": [0, 0, 0.25, 0, 1, 1, 0.5, 0]})", "mem");
  EXPECT_EQ(two.resampledPieces(), 1u);
  ASSERT_EQ(two.nodes().size(), 3u);
  EXPECT_DOUBLE_EQ(two.evaluate(0.25).a, 0.5);
  EXPECT_DOUBLE_EQ(two.evaluate(0.125).a, 0.25);
  EXPECT_DOUBLE_EQ(two.evaluate(0.625).a, 0.75);
  // Sharpness 1: a step at the midpoint.
  const TransferFunction step = TransferFunction::fromParaViewJsonText(
      R"({"RGBPoints": [0, 1, 1, 1], "Points": [0, 0.2, 0.6, 1, 1, 0.8, 0.5, 0]})", "mem");
  EXPECT_EQ(step.evaluate(0.59).a, 0.2);
  EXPECT_EQ(step.evaluate(0.6).a, 0.8);
  EXPECT_EQ(step.evaluate(0.99).a, 0.8);
  // In between: VTK's Hermite curve, resampled within the tolerance.
  const TransferFunction curve = TransferFunction::fromParaViewJsonText(
      R"({"RGBPoints": [0, 1, 1, 1, 3, 1, 1, 1],
          "Points": [0, 0.1, 0.3, 0.4, 1, 0.9, 0.7, 0, 2, 0.2, 0.5, 0.995, 3, 0.6, 0.5, 0]})",
      "mem");
  EXPECT_GT(curve.resampledPieces(), 3u);
  double worst = 0;
  for (int i = 0; i <= 3000; ++i) {
    const double x = 3.0 * i / 3000;
    const int k = std::min(int(x), 2);
    const double nodes[4][4] = {{0, .1, .3, .4}, {1, .9, .7, 0}, {2, .2, .5, .995}, {3, .6, .5, 0}};
    const double exact = TransferFunction::shapeOpacity(nodes[k][1], nodes[k + 1][1], nodes[k][2],
                                                        nodes[k][3], x - k);
    worst = std::max(worst, std::abs(curve.evaluate(x).a - exact));
  }
  EXPECT_LT(worst, TransferFunction::kResampleTolerance);
  // VTK 9.1 values.
  EXPECT_NEAR(curve.evaluate(0.4).a, 0.745509529, 1e-3);
  EXPECT_NEAR(curve.evaluate(1.8).a, 0.433333333, 1e-9);
  EXPECT_EQ(curve.evaluate(2.4).a, 0.2);
  EXPECT_EQ(curve.evaluate(2.5).a, 0.6);
}

TEST(TransferFunctionTest, EveryShippedPresetLoads) {
  const auto names = TransferFunction::presetNames();
  for (const char* expected : {"constant", "cool-warm", "default", "peak", "viridis"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  for (const auto& n : names) {
    SCOPED_TRACE(n);
    const TransferFunction a = TransferFunction::load(n);
    const TransferFunction b = TransferFunction::load(n + ".json");
    EXPECT_EQ(a.nodes().size(), b.nodes().size());
    EXPECT_FALSE(a.name.empty());
    EXPECT_EQ(a.lo(), 0.0);
    EXPECT_EQ(a.hi(), 1.0);
    // The file on disk parses the same as the embedded copy.
    const TransferFunction c =
        TransferFunction::fromParaViewJson(std::string(PTVR_SOURCE_DIR) + "/presets/" + n + ".json");
    ASSERT_EQ(a.nodes().size(), c.nodes().size());
    for (std::size_t i = 0; i < a.nodes().size(); ++i) EXPECT_EQ(a.nodes()[i].x, c.nodes()[i].x);
  }
  const TransferFunction constant = TransferFunction::load("constant");
  for (double x : {-1.0, 0.0, 0.3, 1.0, 2.0}) EXPECT_EQ(constant.evaluate(x), glm::dvec4(1, 1, 1, 1));
  const TransferFunction peak = TransferFunction::load("peak");
  EXPECT_EQ(peak.evaluate(0.5).a, 0.0);
  EXPECT_EQ(peak.evaluate(0.6).a, 1.0);
  EXPECT_DOUBLE_EQ(peak.evaluate(0.625).a, 0.5);
  EXPECT_EQ(peak.evaluate(0.7).a, 0.0);
  // Breakpoints merge without spurious steps: peak has colour nodes at 0, 0.6, 1 and
  // opacity nodes at 0, 0.55, 0.6, 0.65, 1.
  EXPECT_EQ(peak.nodes().size(), 5u);
  const TransferFunction def = TransferFunction::load("default");
  EXPECT_EQ(def.nodes().size(), 4u);
  EXPECT_EQ(def.evaluate(0).a, 0.0);
  EXPECT_DOUBLE_EQ(def.evaluate(1).a, 0.5);
  EXPECT_EQ(def.resampledPieces(), 0u);
  const TransferFunction vir = TransferFunction::load("viridis");
  EXPECT_EQ(vir.nodes().size(), 33u);
  expectRgb(vir.evaluate(0.501960784), 0.127568, 0.566949, 0.550556, 1e-12, 0.5);
}

TEST(TransferFunctionTest, LoadFileOrUnknownName) {
  const std::string path = writeFile("custom.json", R"({"RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1]})");
  EXPECT_EQ(TransferFunction::load(path).nodes().size(), 2u);
  expectError([] { TransferFunction::load("no-such-preset"); },
              {"no-such-preset", "cool-warm", "default", "viridis"});
}
