#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bench/SceneFile.h"
#include "core/Error.h"
#include "core/IsoSurface.h"
#include "scene/IsoOptionText.h"

using namespace ptvr::bench;

namespace {

std::vector<BenchScene> parse(const std::string& text) {
  return parseSceneFileText(text, "scenes.json", "/data/bench", "/data/shared");
}

// The message of the Error that parsing `text` throws ("" when none is thrown).
std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const ptvr::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(BenchSceneFileTest, ReadsEveryKeyIntoViewOptions) {
  const auto scenes = parse(R"({
    "defaults": {"size": [64, 32], "zoom": 1.5},
    "scenes": [
      {"name": "fin", "mesh": "${shared}/bluntfin/xyz.bin", "q": "${shared}/bluntfin/q.bin",
       "format": "plot3d", "array": "Density", "time_step": 2, "tf": "viridis",
       "scalar_range": [0.5, 2], "unit_distance": 0.25, "azimuth": 30, "elevation": -10,
       "parallel": true, "parallel_scale": 3, "camera_position": [1, 2, 3],
       "focal_point": [0, 0, 0.5], "view_up": [0, 0, 1], "view_angle": 20,
       "clipping_range": [0.1, 100]},
      {"name": "post", "mesh": "../meshes/post.vtk", "size": "16x16", "tf": "my-tf.json"}
    ]})");
  ASSERT_EQ(scenes.size(), 2u);
  const auto& v = scenes[0].view;
  EXPECT_EQ(scenes[0].name, "fin");
  EXPECT_EQ(v.mesh.path, "/data/shared/bluntfin/xyz.bin");
  EXPECT_EQ(v.mesh.qFile, "/data/shared/bluntfin/q.bin");
  EXPECT_EQ(v.mesh.format, "plot3d");
  EXPECT_EQ(v.mesh.array, "Density");
  EXPECT_EQ(v.mesh.timeStep, 2);
  EXPECT_EQ(v.tf.tf, "viridis");  // a shipped preset stays a name
  EXPECT_EQ(*v.tf.scalarRange, "0.5,2");
  EXPECT_DOUBLE_EQ(*v.tf.unitDistance, 0.25);
  EXPECT_EQ(v.size, "64,32");  // from defaults
  EXPECT_DOUBLE_EQ(v.camera.zoom, 1.5);
  EXPECT_DOUBLE_EQ(v.camera.azimuth, 30);
  EXPECT_DOUBLE_EQ(v.camera.elevation, -10);
  EXPECT_TRUE(v.camera.parallel);
  EXPECT_DOUBLE_EQ(*v.camera.parallelScale, 3);
  EXPECT_EQ(*v.camera.position, "1,2,3");
  EXPECT_EQ(*v.camera.focalPoint, "0,0,0.5");
  EXPECT_EQ(*v.camera.viewUp, "0,0,1");
  EXPECT_DOUBLE_EQ(*v.camera.viewAngle, 20);
  EXPECT_EQ(*v.camera.clippingRange, "0.10000000000000001,100");

  const auto& p = scenes[1].view;
  EXPECT_EQ(p.mesh.path, "/data/meshes/post.vtk");  // relative to the file's folder
  EXPECT_EQ(p.tf.tf, "/data/bench/my-tf.json");     // a file is a path
  EXPECT_EQ(p.size, "16x16");
  EXPECT_FALSE(p.camera.parallel);
}

TEST(BenchSceneFileTest, AcceptsABareList) {
  const auto scenes = parse(R"([{"name": "a", "mesh": "/abs/a.vtu"}])");
  ASSERT_EQ(scenes.size(), 1u);
  EXPECT_EQ(scenes[0].view.mesh.path, "/abs/a.vtu");
  EXPECT_EQ(scenes[0].view.size, "512,512");  // the CLI default
}

TEST(BenchSceneFileTest, ErrorsNameTheFileTheSceneAndTheKey) {
  EXPECT_EQ(errorOf(R"([{"name": "a", "mesh": "m.vtu", "zoom": "big"}])"),
            "scenes.json: scene 'a': key 'zoom': expected a number, got string");
  EXPECT_NE(errorOf(R"([{"name": "a", "mesh": "m.vtu", "azimut": 3}])")
                .find("scenes.json: scene 'a': key 'azimut': unknown key; valid: "),
            std::string::npos);
  EXPECT_EQ(errorOf(R"([{"name": "a"}])"), "scenes.json: scene 'a': key 'mesh': missing");
  EXPECT_EQ(errorOf(R"([{"mesh": "m.vtu"}])"), "scenes.json: scene 1: key 'name': missing");
  EXPECT_EQ(errorOf(R"([{"name": "a", "mesh": "m.vtu", "size": [1, 2, 3]}])"),
            "scenes.json: scene 'a': key 'size': expected a list of 2 numbers");
  EXPECT_EQ(errorOf(R"([{"name": "a", "mesh": "m.vtu", "view_up": [0, "1", 0]}])"),
            "scenes.json: scene 'a': key 'view_up': expected a list of 3 numbers, got an "
            "element of type string");
  EXPECT_EQ(errorOf(R"([{"name": "a", "mesh": "m.vtu", "parallel": 1}])"),
            "scenes.json: scene 'a': key 'parallel': expected true or false, got number");
  EXPECT_EQ(errorOf(R"([{"name": "a", "mesh": "m"}, {"name": "a", "mesh": "n"}])"),
            "scenes.json: scene 'a': key 'name': the name is used twice");
  EXPECT_EQ(errorOf(R"({"scenes": [], "extra": 1})"),
            "scenes.json: key 'extra': unknown top-level key; valid: defaults, scenes");
  EXPECT_EQ(errorOf(R"({"defaults": {}})"), "scenes.json: key 'scenes': missing");
  EXPECT_EQ(errorOf(R"({"scenes": 3})"),
            "scenes.json: key 'scenes': expected a list of scenes, got number");
  EXPECT_EQ(errorOf(R"({"defaults": {"zoom": -1}, "scenes": [{"name": "a", "mesh": "m"}]})"),
            "scenes.json: defaults: key 'zoom': must be positive");
  EXPECT_EQ(errorOf(R"([3])"), "scenes.json: scene 1: expected an object, got number");
  EXPECT_EQ(errorOf("[{").rfind("scenes.json: not valid JSON: ", 0), 0u);
}

TEST(BenchSceneFileTest, ReadSceneFileResolvesAgainstItsFolderAndReportsMissingFiles) {
  const auto dir = std::filesystem::path(PTVR_TEST_OUTPUT) / "bench-scenefile";
  std::filesystem::create_directories(dir);
  const auto file = dir / "s.json";
  std::ofstream(file) << R"([{"name": "here", "mesh": "nothing-here.vtu"},
                             {"name": "post", "mesh": "${shared}/post.vtk"}])";
  const auto scenes = readSceneFile(file.string(), std::string(PTVR_SOURCE_DIR) + "/meshes");
  ASSERT_EQ(scenes.size(), 2u);
  EXPECT_EQ(scenes[0].view.mesh.path, (dir / "nothing-here.vtu").string());
  ASSERT_EQ(missingFiles(scenes[0]).size(), 1u);
  EXPECT_TRUE(missingFiles(scenes[1]).empty());
  try {
    readSceneFile((dir / "absent.json").string(), "");
    FAIL() << "no error for a missing scene file";
  } catch (const ptvr::Error& e) {
    EXPECT_NE(std::string(e.what()).find("absent.json"), std::string::npos);
  }
}

// Hostile scene files (issue 7): every one an Error naming the file, never another
// exception type.
TEST(BenchSceneFileTest, HostileFilesAreErrors) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"scenes": [{"name": "a", "mesh": "m.vtk", "zoom": 1e999}]})", "not valid JSON"},
      {std::string("\x89PNG\r\n\x1a\n", 8), "not valid JSON"},
      {R"({"scenes": [{"name": "a", "mesh": "m.vtk", "time_step": 99999999999}]})", "time_step"},
      {R"({"scenes": [{"name": "a", "mesh": "m.vtk", "time_step": -1}]})", "time_step"},
      {R"({"scenes": [{"name": "a", "mesh": "m.vtk", "size": [1, 2, 3]}]})", "size"},
      {R"({"scenes": [{"name": "a", "mesh": "m.vtk", "view_angle": 180}]})", "view_angle"},
      {R"({"scenes": [{"name": 7, "mesh": "m.vtk"}]})", "name"},
      {R"({"scenes": {"name": "a"}})", "expected a list of scenes"},
      {std::string(100000, '[') + std::string(100000, ']'), "scenes"},
      {R"({"scenes": [{"name": "a", "mesh": "m.vtk"}, {"name": "a", "mesh": "n.vtk"}]})", "used twice"},
  };
  for (const auto& [text, part] : cases) {
    SCOPED_TRACE(text.substr(0, 80));
    const std::string msg = errorOf(text);
    EXPECT_NE(msg.find("scenes.json"), std::string::npos) << msg;
    EXPECT_NE(msg.find(part), std::string::npos) << msg;
  }
}

// Iso-surface keys (issue #6) fill the same IsoOptions as --iso, --light and --volume.
TEST(BenchSceneFileTest, ReadsIsoLightAndVolume) {
  const auto scenes = parse(R"([
      {"name": "text", "mesh": "m.vtk", "iso": "0.3:red:0.5,0.7", "light": "1,2,3:0.1,0.8,0.2,20",
       "volume": false},
      {"name": "list", "mesh": "m.vtk",
       "iso": [0.25, {"value": 0.5, "color": "#00ff00"}, {"value": 0.75, "opacity": 0.4},
               {"value": 1, "color": [1, 0.5, 0], "opacity": 1}],
       "light": [4, 5, 6]},
      {"name": "object", "mesh": "m.vtk", "iso": [0.5],
       "light": {"position": "headlight", "material": {"specular": 0.5, "shininess": 10}}},
      {"name": "plain", "mesh": "m.vtk"}])");
  ASSERT_EQ(scenes.size(), 4u);
  EXPECT_EQ(scenes[0].view.iso.iso, "0.3:red:0.5,0.7");
  EXPECT_EQ(scenes[0].view.iso.light, "1,2,3:0.1,0.8,0.2,20");
  EXPECT_EQ(scenes[0].view.iso.volume, "off");
  const auto surfaces = ptvr::parseIsoSurfaces("iso", scenes[1].view.iso.iso);
  ASSERT_EQ(surfaces.size(), 4u);
  EXPECT_DOUBLE_EQ(surfaces[0].value, 0.25);
  EXPECT_EQ(surfaces[0].color, ptvr::isoPaletteColor(0));
  EXPECT_EQ(surfaces[1].color, glm::dvec3(0, 1, 0));
  EXPECT_EQ(surfaces[2].color, ptvr::isoPaletteColor(2));
  EXPECT_DOUBLE_EQ(surfaces[2].opacity, 0.4);
  EXPECT_NEAR(surfaces[3].color.g, 128.0 / 255.0, 1e-12);
  EXPECT_EQ(scenes[1].view.iso.light, "4,5,6");
  EXPECT_EQ(scenes[1].view.iso.volume, "on");
  const auto light = ptvr::parseLight("light", scenes[2].view.iso.light);
  EXPECT_TRUE(light.headlight);
  EXPECT_DOUBLE_EQ(light.specular, 0.5);
  EXPECT_DOUBLE_EQ(light.shininess, 10);
  EXPECT_DOUBLE_EQ(light.ambient, ptvr::Light{}.ambient);
  EXPECT_EQ(scenes[3].view.iso.iso, "");  // the CLI defaults
  EXPECT_EQ(scenes[3].view.iso.light, "headlight");
  EXPECT_EQ(scenes[3].view.iso.volume, "on");
}

TEST(BenchSceneFileTest, IsoErrorsNameTheFileTheSceneAndTheKey) {
  auto starts = [](const std::string& msg, const std::string& prefix) {
    return msg.rfind(prefix, 0) == 0;
  };
  EXPECT_TRUE(starts(errorOf(R"([{"name": "a", "mesh": "m", "iso": "0.5:purpleish"}])"),
                     "scenes.json: scene 'a': key 'iso': "));
  EXPECT_EQ(errorOf(R"([{"name": "a", "mesh": "m", "iso": [{"color": "red"}]}])"),
            "scenes.json: scene 'a': key 'iso': item 1: 'value': missing");
  EXPECT_EQ(errorOf(R"([{"name": "a", "mesh": "m", "iso": [0.1, {"value": 1, "colr": "red"}]}])"),
            "scenes.json: scene 'a': key 'iso': item 2: 'colr': unknown key; valid: value, color, opacity");
  EXPECT_TRUE(starts(errorOf(R"([{"name": "a", "mesh": "m", "iso": [{"value": 1, "opacity": 2}]}])"),
                     "scenes.json: scene 'a': key 'iso': "));
  EXPECT_EQ(errorOf(R"([{"name": "a", "mesh": "m", "iso": 3}])"),
            "scenes.json: scene 'a': key 'iso': expected the --iso text or a list of surfaces, got number");
  EXPECT_TRUE(starts(errorOf(R"([{"name": "a", "mesh": "m", "light": "sun"}])"),
                     "scenes.json: scene 'a': key 'light': "));
  EXPECT_EQ(errorOf(R"([{"name": "a", "mesh": "m", "light": [1, 2]}])"),
            "scenes.json: scene 'a': key 'light': expected a list of 3 numbers");
  EXPECT_EQ(errorOf(R"([{"name": "a", "mesh": "m", "light": {"where": "headlight"}}])"),
            "scenes.json: scene 'a': key 'light': 'where': unknown key; valid: position, material");
  EXPECT_EQ(errorOf(R"([{"name": "a", "mesh": "m", "volume": "off"}])"),
            "scenes.json: scene 'a': key 'volume': expected true or false, got string");
  EXPECT_EQ(errorOf(R"([{"name": "a", "mesh": "m", "volume": false}])"),
            "scenes.json: scene 'a': key 'volume': false draws nothing without iso-surfaces (key 'iso')");
  // Unknown keys are still reported, and the list of valid ones names the new keys.
  const std::string unknown = errorOf(R"([{"name": "a", "mesh": "m", "isos": "1"}])");
  EXPECT_TRUE(starts(unknown, "scenes.json: scene 'a': key 'isos': unknown key; valid: "));
  for (const char* k : {"iso", "light", "volume", "series", "prefetch", "static_frames", "modes"})
    EXPECT_NE(unknown.find(std::string(k) + ","), std::string::npos) << k;
}

// "orbit": degrees of azimuth between consecutive frames, for static scenes only.
TEST(BenchSceneFileTest, ReadsOrbit) {
  const auto scenes = parse(R"({"defaults": {"orbit": 5}, "scenes": [
      {"name": "a", "mesh": "m.vtk"}, {"name": "b", "mesh": "m.vtk", "orbit": -12.5}]})");
  ASSERT_EQ(scenes.size(), 2u);
  EXPECT_EQ(scenes[0].orbit, 5.0);
  EXPECT_EQ(scenes[1].orbit, -12.5);
  EXPECT_EQ(parse(R"([{"name": "c", "mesh": "m.vtk"}])").at(0).orbit, 0.0);
  EXPECT_EQ(errorOf(R"([{"name": "a", "mesh": "m", "orbit": 500}])"),
            "scenes.json: scene 'a': key 'orbit': expected degrees in [-180, 180], got 500");
  EXPECT_EQ(errorOf(R"([{"name": "a", "series": "s.pvd", "orbit": 5}])"),
            "scenes.json: scene 'a': key 'orbit': only for a static scene (one with mesh)");
}

// Playback scenarios (issue #8): "series" instead of "mesh".
TEST(BenchSceneFileTest, ReadsPlaybackScenes) {
  const auto scenes = parse(R"({"defaults": {"size": [32, 32], "prefetch": [0, 1, 4]}, "scenes": [
      {"name": "play", "series": "${shared}/o2/run.pvd", "static_frames": 2,
       "modes": "hapt/radix/*"},
      {"name": "glob", "series": "one.vtu", "array": "field_*", "prefetch": 2},
      {"name": "still", "mesh": "m.vtk"}]})");
  ASSERT_EQ(scenes.size(), 3u);
  EXPECT_TRUE(scenes[0].isPlayback());
  EXPECT_EQ(scenes[0].series, "/data/shared/o2/run.pvd");
  EXPECT_TRUE(scenes[0].view.mesh.path.empty());
  EXPECT_EQ(scenes[0].prefetch, (std::vector<std::size_t>{0, 1, 4}));
  EXPECT_EQ(scenes[0].staticFrames, 2);
  EXPECT_EQ(scenes[0].modes, "hapt/radix/*");
  EXPECT_EQ(scenes[1].series, "/data/bench/one.vtu");
  EXPECT_EQ(scenes[1].view.mesh.array, "field_*");
  EXPECT_EQ(scenes[1].prefetch, (std::vector<std::size_t>{2}));
  EXPECT_EQ(scenes[1].staticFrames, 3);
  EXPECT_FALSE(scenes[2].isPlayback());

  EXPECT_EQ(errorOf(R"([{"name": "a", "mesh": "m", "series": "s.pvd"}])"),
            "scenes.json: scene 'a': key 'series': give either mesh (a static scene) or series "
            "(playback), not both");
  EXPECT_EQ(errorOf(R"([{"name": "a", "series": "s.pvd", "time_step": 2}])"),
            "scenes.json: scene 'a': key 'time_step': a series plays all its steps; time_step is for a mesh");
  EXPECT_EQ(errorOf(R"([{"name": "a", "mesh": "m", "prefetch": 2}])"),
            "scenes.json: scene 'a': key 'prefetch': only for a playback scene (one with series)");
  EXPECT_EQ(errorOf(R"([{"name": "a", "series": "s.pvd", "prefetch": [1, -1]}])"),
            "scenes.json: scene 'a': key 'prefetch': expected a whole number in 0..1000");
  EXPECT_EQ(errorOf(R"([{"name": "a", "series": "s.pvd", "prefetch": []}])"),
            "scenes.json: scene 'a': key 'prefetch': expected at least one depth");
  EXPECT_EQ(errorOf(R"([{"name": "a"}])"), "scenes.json: scene 'a': key 'mesh': missing");
  EXPECT_EQ(errorOf(R"({"defaults": {"series": "s.pvd"}, "scenes": []})"),
            "scenes.json: defaults: key 'series': belongs to each scene");

  // A missing series (its file, or a pattern's folder) makes the scene "missing".
  BenchScene s = scenes[0];
  EXPECT_EQ(missingFiles(s), std::vector<std::string>{"/data/shared/o2/run.pvd"});
  s.series = "/no/such/folder/run_%04d.vtu";
  EXPECT_EQ(missingFiles(s), std::vector<std::string>{"/no/such/folder"});
  s.series = std::string(PTVR_SOURCE_DIR) + "/meshes/run_%04d.vtu";
  EXPECT_TRUE(missingFiles(s).empty());
}

TEST(BenchSceneFileTest, BrickKeysSizeTheScenesBricks) {
  const auto scenes = parse(R"([{"name": "a", "mesh": "m.vtu", "brick_cells": 5000},
                                {"name": "b", "mesh": "m.vtu", "gpu_memory": "256M"}])");
  ASSERT_EQ(scenes.size(), 2u);
  EXPECT_EQ(scenes[0].view.rendererOptions.bricks.brickCells, std::optional<std::size_t>(5000));
  EXPECT_EQ(scenes[1].view.rendererOptions.bricks.gpuMemory, std::optional<std::string>("256M"));
  EXPECT_EQ(errorOf(R"([{"name": "a", "mesh": "m.vtu", "brick_cells": 0}])"),
            "scenes.json: scene 'a': key 'brick_cells': --brick-cells: '0' must be a whole number of cells, 1 or more");
  EXPECT_NE(errorOf(R"([{"name": "a", "mesh": "m.vtu", "gpu_memory": "lots"}])")
                .find("scenes.json: scene 'a': key 'gpu_memory': --gpu-memory: 'lots' is not a size"),
            std::string::npos);
}
