#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bench/SceneFile.h"
#include "core/Error.h"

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
