// ParaView preset JSON into a TransferFunction (io/TransferFunctionFile.h): files and
// text, the shipped presets, the error messages naming the file and the key at fault,
// and presets whose non-linear pieces are resampled, against VTK's exact curves. The
// suite keeps its name (TransferFunctionTest) from when it lived in tests/core.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../common/ColorChecks.h"
#include "../common/ErrorChecks.h"
#include "core/Error.h"
#include "core/TransferFunction.h"
#include "io/TransferFunctionFile.h"

using namespace ptvr;
using CS = TransferFunction::ColorSpace;

namespace {

using test::expectError;
using test::expectRgb;

std::string writeFile(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(PTVR_TEST_OUTPUT) / "transfer_function";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(TransferFunctionTest, JsonObjectAndOneElementList) {
  const std::string body = R"({"Name": "two", "ColorSpace": "RGB",
      "RGBPoints": [0, 0, 0, 1,  10, 1, 0, 0],
      "Points": [0, 0, 0.5, 0,  10, 0.8, 0.5, 0]})";
  for (const std::string& text : {body, "[" + body + "]"}) {
    const std::string path = writeFile("two.json", text);
    const TransferFunction tf = readParaViewPreset(path);
    EXPECT_EQ(tf.name, "two");
    EXPECT_EQ(tf.resampledPieces(), 0u);
    ASSERT_EQ(tf.nodes().size(), 2u);
    expectRgb(tf.evaluate(5), 0.5, 0, 0.5, 1e-15, 5);
    EXPECT_DOUBLE_EQ(tf.evaluate(5).a, 0.4);
  }
  // Colour and opacity breakpoints merge: every piece linear in both.
  const TransferFunction tf = parseParaViewPreset(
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
  EXPECT_EQ(readParaViewPreset(path).name, "a");
  const TransferFunction b = readParaViewPreset(path, "b");
  EXPECT_EQ(b.name, "b");
  // No Points: ParaView's default ramp 0 -> 1 over the colour range.
  EXPECT_EQ(b.evaluate(2).a, 0.0);
  EXPECT_DOUBLE_EQ(b.evaluate(3).a, 0.25);
  EXPECT_EQ(b.evaluate(6).a, 1.0);
  expectError([&] { readParaViewPreset(path, "c"); },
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
    expectError([&] { readParaViewPreset(path); }, parts);
  }
  expectError([] { readParaViewPreset("/nonexistent/tf.json"); },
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
    expectError([&] { parseParaViewPreset(bad[i].first, "hostile.json"); }, parts);
  }
  // x at the double limit: evaluate and rescale stay finite.
  TransferFunction tf = parseParaViewPreset(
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

TEST(TransferFunctionTest, DivergingResampledWithinTolerance) {
  const TransferFunction tf = loadTransferFunction("cool-warm");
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
    const TransferFunction tf = parseParaViewPreset(
        std::string(R"({"ColorSpace": ")") + space + R"(", "RGBPoints": [0, 0, 0, 1, 2, 1, 1, 0]})", "mem");
    EXPECT_GT(tf.resampledPieces(), 0u);
    const CS cs = std::string(space) == "HSV" ? CS::HSV : std::string(space) == "Lab" ? CS::Lab : CS::CIEDE2000;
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
  const TransferFunction step = parseParaViewPreset(
      R"({"ColorSpace": "Step", "RGBPoints": [0, 1, 0, 0, 1, 0, 0, 1]})", "mem");
  expectRgb(step.evaluate(-1), 1, 0, 0, 0, -1);
  expectRgb(step.evaluate(0.1), 0, 0, 1, 0, 0.1);
  expectRgb(step.evaluate(0.9), 0, 0, 1, 0, 0.9);
}

TEST(TransferFunctionTest, MidpointAndSharpnessShapes) {
  // Sharpness 0, midpoint 0.25: two linear pieces meeting at x = 0.25 with value 0.5.
  const TransferFunction two = parseParaViewPreset(
      R"({"RGBPoints": [0, 1, 1, 1, 1, 1, 1, 1], "Points": [0, 0, 0.25, 0, 1, 1, 0.5, 0]})", "mem");
  EXPECT_EQ(two.resampledPieces(), 1u);
  ASSERT_EQ(two.nodes().size(), 3u);
  EXPECT_DOUBLE_EQ(two.evaluate(0.25).a, 0.5);
  EXPECT_DOUBLE_EQ(two.evaluate(0.125).a, 0.25);
  EXPECT_DOUBLE_EQ(two.evaluate(0.625).a, 0.75);
  // Sharpness 1: a step at the midpoint.
  const TransferFunction step = parseParaViewPreset(
      R"({"RGBPoints": [0, 1, 1, 1], "Points": [0, 0.2, 0.6, 1, 1, 0.8, 0.5, 0]})", "mem");
  EXPECT_EQ(step.evaluate(0.59).a, 0.2);
  EXPECT_EQ(step.evaluate(0.6).a, 0.8);
  EXPECT_EQ(step.evaluate(0.99).a, 0.8);
  // In between: VTK's Hermite curve, resampled within the tolerance.
  const TransferFunction curve = parseParaViewPreset(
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
  const auto names = shippedPresetNames();
  for (const char* expected : {"constant", "cool-warm", "default", "peak", "viridis"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  for (const auto& n : names) {
    SCOPED_TRACE(n);
    const TransferFunction a = loadTransferFunction(n);
    const TransferFunction b = loadTransferFunction(n + ".json");
    EXPECT_EQ(a.nodes().size(), b.nodes().size());
    EXPECT_FALSE(a.name.empty());
    EXPECT_EQ(a.lo(), 0.0);
    EXPECT_EQ(a.hi(), 1.0);
    // The file on disk parses the same as the embedded copy.
    const TransferFunction c =
        readParaViewPreset(std::string(PTVR_SOURCE_DIR) + "/presets/" + n + ".json");
    ASSERT_EQ(a.nodes().size(), c.nodes().size());
    for (std::size_t i = 0; i < a.nodes().size(); ++i) EXPECT_EQ(a.nodes()[i].x, c.nodes()[i].x);
  }
  const TransferFunction constant = loadTransferFunction("constant");
  for (double x : {-1.0, 0.0, 0.3, 1.0, 2.0}) EXPECT_EQ(constant.evaluate(x), glm::dvec4(1, 1, 1, 1));
  const TransferFunction peak = loadTransferFunction("peak");
  EXPECT_EQ(peak.evaluate(0.5).a, 0.0);
  EXPECT_EQ(peak.evaluate(0.6).a, 1.0);
  EXPECT_DOUBLE_EQ(peak.evaluate(0.625).a, 0.5);
  EXPECT_EQ(peak.evaluate(0.7).a, 0.0);
  // Breakpoints merge without spurious steps: peak has colour nodes at 0, 0.6, 1 and
  // opacity nodes at 0, 0.55, 0.6, 0.65, 1.
  EXPECT_EQ(peak.nodes().size(), 5u);
  const TransferFunction def = loadTransferFunction("default");
  EXPECT_EQ(def.nodes().size(), 4u);
  EXPECT_EQ(def.evaluate(0).a, 0.0);
  EXPECT_DOUBLE_EQ(def.evaluate(1).a, 0.5);
  EXPECT_EQ(def.resampledPieces(), 0u);
  const TransferFunction vir = loadTransferFunction("viridis");
  EXPECT_EQ(vir.nodes().size(), 33u);
  expectRgb(vir.evaluate(0.501960784), 0.127568, 0.566949, 0.550556, 1e-12, 0.5);
}

TEST(TransferFunctionTest, LoadFileOrUnknownName) {
  const std::string path = writeFile("custom.json", R"({"RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1]})");
  EXPECT_EQ(loadTransferFunction(path).nodes().size(), 2u);
  expectError([] { loadTransferFunction("no-such-preset"); },
              {"no-such-preset", "cool-warm", "default", "viridis"});
}
