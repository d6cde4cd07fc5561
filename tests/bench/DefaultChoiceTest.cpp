// renderers/DefaultChoice: what `--renderer auto` draws with, and `ptvr bench --modes
// default`. The device half is checked against this machine's own GL (llvmpipe here and
// in CI; a GPU elsewhere), so the test holds on either.
#include "renderers/DefaultChoice.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/BenchRunner.h"
#include "bench/Modes.h"
#include "bench/SceneFile.h"
#include "core/Error.h"
#include "renderers/Builtin.h"
#include "../common/ErrorChecks.h"

using namespace ptvr;

namespace {

const bool kRegistered = (registerBuiltinRenderers(), true);

RendererOptions with(const std::string& key, const std::string& value) {
  RendererOptions o;
  o.params[key] = value;
  return o;
}

TEST(DefaultChoiceTest, SoftwareRasterizersAreNamedByMesa) {
  EXPECT_TRUE(isSoftwareRasterizer("llvmpipe (LLVM 15.0.6, 256 bits)"));
  EXPECT_TRUE(isSoftwareRasterizer("softpipe"));
  EXPECT_TRUE(isSoftwareRasterizer("Mesa X11 swrast"));
  EXPECT_FALSE(isSoftwareRasterizer("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
  EXPECT_FALSE(isSoftwareRasterizer("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.6)"));
}

TEST(DefaultChoiceTest, AnOptionOnlyOneRendererTakesDecides) {
  EXPECT_EQ(chooseDefaultRenderer(with("interp", "exact")).renderer, "hapt");
  EXPECT_EQ(chooseDefaultRenderer(with("integrate", "preint")).renderer, "hapt");
  EXPECT_EQ(chooseDefaultRenderer(with("max-opacity", "1")).renderer, "raycast");
  RendererOptions sorted;
  sorted.sorter = "mpvonc";
  const RendererChoice c = chooseDefaultRenderer(sorted);
  EXPECT_EQ(c.renderer, "hapt");
  EXPECT_NE(c.why.find("--sorter"), std::string::npos) << c.why;
}

TEST(DefaultChoiceTest, TwoRenderersOptionsAreAnErrorNamingBoth) {
  RendererOptions o = with("interp", "exact");
  o.params["max-opacity"] = "1";
  test::expectError([&] { chooseDefaultRenderer(o); }, {"--interp", "--max-opacity", "--renderer"});
}

TEST(DefaultChoiceTest, TheDeviceDecidesOtherwise) {
  RendererOptions osmesa;
  osmesa.backend = "osmesa";
  const RendererChoice soft = chooseDefaultRenderer(osmesa);
  EXPECT_EQ(soft.renderer, "raycast");
  EXPECT_NE(soft.why.find("OSMesa"), std::string::npos) << soft.why;

  const std::string gl = probeGlRenderer("egl");
  const RendererChoice egl = chooseDefaultRenderer({});
  EXPECT_EQ(egl.renderer, gl.empty() || isSoftwareRasterizer(gl) ? "raycast" : "hapt") << egl.why;
  if (!gl.empty()) EXPECT_NE(egl.why.find(gl), std::string::npos) << egl.why;
  EXPECT_EQ(RendererRegistry::instance().choose({}).renderer, egl.renderer);  // the registered chooser
}

TEST(DefaultChoiceTest, BenchDefaultModeIsTheChoiceAtItsDeclaredDefaults) {
  const bench::BenchMode m = bench::defaultMode({});
  const RendererChoice c = chooseDefaultRenderer({});
  EXPECT_EQ(m.renderer, c.renderer);
  EXPECT_EQ(m.name.rfind("default=" + c.renderer + "/", 0), 0u) << m.name;
  for (const auto& p : RendererRegistry::instance().params(c.renderer))
    EXPECT_EQ(m.options.params.at(p.key), p.defaultValue) << p.key;
  const auto selected = bench::selectModes("default");
  ASSERT_EQ(selected.size(), 1u);
  EXPECT_EQ(selected[0].name, m.name);
}

// A scene whose own `modes` names only hapt still measures the default mode: what a
// plain render of that scene draws with, within the accuracy bar of the reference.
TEST(DefaultChoiceTest, EverySceneMeasuresTheDefaultMode) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(PTVR_TEST_OUTPUT) / "bench-default";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path sceneFile = dir / "scenes.json";
  std::ofstream(sceneFile) << R"({"defaults": {"size": [32, 24]}, "scenes": [
      {"name": "post", "mesh": ")" << PTVR_SOURCE_DIR << R"(/meshes/post.vtk", "azimuth": 30,
       "modes": "hapt/*"}]})";
  bench::BenchConfig config;
  config.frames = 2;
  config.outDir = (dir / "out").string();
  std::ostringstream table, progress;
  const auto report = bench::runBench(bench::readSceneFile(sceneFile.string(), dir.string()),
                                      bench::selectModes("default"), config, table, progress);
  ASSERT_EQ(report.scenes.size(), 1u) << progress.str();
  const auto& modes = report.scenes[0].modes;
  ASSERT_EQ(modes.size(), 2u) << table.str();  // the reference row and the default
  EXPECT_TRUE(bench::isDefaultMode(modes[1].mode)) << modes[1].mode;
  ASSERT_EQ(modes[1].status, "ok");
  EXPECT_LE(modes[1].error.rmse, 0.002);
  EXPECT_LE(modes[1].error.maxAbs, 3.0 / 255);
}

}  // namespace
