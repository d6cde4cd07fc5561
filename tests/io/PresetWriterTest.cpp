// Writing ParaView presets (io/TransferFunctionFile.h): what ptvr writes reads back to
// the same nodes and the same function, in every colour space, and is a file ParaView's
// format accepts key by key (tests/common/ParaViewPresetFormat.h). The format check
// itself is tested on files ParaView would reject.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "../common/ErrorChecks.h"
#include "../common/ParaViewPresetFormat.h"
#include "core/TransferFunctionNodes.h"
#include "io/TransferFunctionFile.h"

using namespace ptvr;
using CS = TransferFunction::ColorSpace;

namespace {

std::string scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(PTVR_TEST_OUTPUT) / "preset_writer";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TransferFunctionNodes sample(CS space) {
  TransferFunctionNodes n;
  n.space = space;
  n.name = "edited";
  // Values that need all 17 digits, to check that they come back exact.
  n.colour = {{-0.1, {0.1, 0.2, 0.3}}, {0.3333333333333333, {1.0, 0.5, 0.0}}, {2.0 / 3.0, {0.0, 0.0, 1.0}}};
  n.opacity = {{-0.1, 0.0, 0.5, 0.0}, {0.1234567890123457, 0.8, 0.3, 0.4}, {2.0 / 3.0, 0.25, 0.5, 0.0}};
  return n;
}

}  // namespace

TEST(PresetWriterTest, RoundTripInEveryColorSpace) {
  for (CS cs : {CS::RGB, CS::HSV, CS::HSVWrap, CS::Lab, CS::CIEDE2000, CS::Diverging, CS::Step}) {
    SCOPED_TRACE(int(cs));
    const TransferFunctionNodes n = sample(cs);
    const std::string path = scratch("round_trip.json");
    writeParaViewPreset(n, path);
    const std::string text = readText(path);
    EXPECT_EQ(test::paraViewPresetProblems(text), std::vector<std::string>{}) << text;
    const TransferFunctionNodes back = readParaViewPresetNodes(path);
    EXPECT_EQ(back, n);
    EXPECT_EQ(readParaViewPreset(path).nodes(), n.build().nodes());
  }
}

TEST(PresetWriterTest, WritesParaViewsKeys) {
  const std::string text = formatParaViewPreset(sample(CS::HSVWrap));
  const auto doc = nlohmann::json::parse(text);
  ASSERT_TRUE(doc.is_array());
  ASSERT_EQ(doc.size(), 1u);
  EXPECT_EQ(doc[0]["Name"], "edited");
  EXPECT_EQ(doc[0]["ColorSpace"], "HSV");
  EXPECT_EQ(doc[0]["HSVWrap"], 1);
  EXPECT_EQ(doc[0]["RGBPoints"].size(), 12u);
  EXPECT_EQ(doc[0]["Points"].size(), 12u);
  EXPECT_EQ(nlohmann::json::parse(formatParaViewPreset(sample(CS::CIEDE2000)))[0]["ColorSpace"], "Lab/CIEDE2000");
  EXPECT_FALSE(nlohmann::json::parse(formatParaViewPreset(sample(CS::Lab)))[0].contains("HSVWrap"));
}

// The checker finds what ParaView would reject (so that a passing check means something).
TEST(PresetWriterTest, FormatCheckRejects) {
  const auto problems = [](const std::string& t) { return test::paraViewPresetProblems(t).size(); };
  EXPECT_EQ(problems(R"([{"Name": "ok", "ColorSpace": "Lab", "RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1]}])"), 0u);
  EXPECT_GT(problems(R"({"Name": "not a list", "RGBPoints": [0, 0, 0, 0]})"), 0u);
  EXPECT_GT(problems(R"([{"Name": 3, "RGBPoints": [0, 0, 0, 0]}])"), 0u);
  EXPECT_GT(problems(R"([{"Name": "a", "ColorSpace": "CIEDE", "RGBPoints": [0, 0, 0, 0]}])"), 0u);
  EXPECT_GT(problems(R"([{"Name": "a", "RGBPoints": [0, 0, 0]}])"), 0u);
  EXPECT_GT(problems(R"([{"Name": "a", "RGBPoints": [1, 0, 0, 0, 0, 1, 1, 1]}])"), 0u);
  EXPECT_GT(problems(R"([{"Name": "a", "RGBPoints": [0, 0, 0, 2]}])"), 0u);
  EXPECT_GT(problems(R"([{"Name": "a", "RGBPoints": [0, 0, 0, 0], "Points": [0, 1, 0.5, "x"]}])"), 0u);
  EXPECT_GT(problems(R"([{"Name": "a", "RGBPoints": [0, 0, 0, 0], "HSVWrap": "yes"}])"), 0u);
  EXPECT_GT(problems(R"([{"Name": "a", "RGBPoints": [0, 0, 0, 0], "Opacity": 1}])"), 0u);
}

// Nodes the reader would refuse are not written, and an unwritable path names itself.
TEST(PresetWriterTest, RefusesWhatItCouldNotReadBack) {
  TransferFunctionNodes n = sample(CS::RGB);
  n.opacity.clear();
  test::expectError([&] { writeParaViewPreset(n, scratch("empty_points.json")); }, {"Points"});
  EXPECT_FALSE(std::filesystem::exists(scratch("empty_points.json")));
  test::expectError([&] { writeParaViewPreset(sample(CS::RGB), "/nonexistent-dir/x.json"); },
                    {"/nonexistent-dir/x.json"});
}
