// A tiny end-to-end run: the bundled post.vtk at 32×32 with the reference as the only
// mode. The reference against itself must give an error of exactly 0, the second run
// must take the reference from the cache, and the CSV/JSON must hold the rows.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench/BenchRunner.h"
#include "bench/Results.h"
#include "io/MeshReader.h"
#include "io/MeshWriter.h"
#include "reference/ReferenceRenderer.h"
#include "render/Renderer.h"
#include "renderers/Builtin.h"
#include "scene/ViewOptions.h"
#include "sort/Sorter.h"

using namespace ptvr;
using namespace ptvr::bench;

namespace fs = std::filesystem;

namespace {

void registerReference() { registerBuiltinRenderers(); }  // idempotent

// An empty folder PTVR_TEST_OUTPUT/name for one test's files.
fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(PTVR_TEST_OUTPUT) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST(BenchRunTest, ReferenceAgainstItselfIsExactAndIsCached) {
  registerReference();
  const fs::path dir = freshDir("bench-run");
  const fs::path sceneFile = dir / "scenes.json";
  std::ofstream(sceneFile) << R"({"defaults": {"size": [32, 32]}, "scenes": [
      {"name": "post", "mesh": ")" << PTVR_SOURCE_DIR << R"(/meshes/post.vtk", "azimuth": 30,
       "elevation": 20},
      {"name": "absent", "mesh": "${shared}/no/such/mesh.vtu"}]})";
  const auto scenes = readSceneFile(sceneFile.string(), (dir / "shared").string());

  BenchConfig config;
  config.frames = 2;
  config.outDir = (dir / "out").string();
  config.referenceOptions.threads = 2;
  const auto modes = benchModes("reference");
  std::ostringstream table, progress;
  const BenchReport first = runBench(scenes, modes, config, table, progress);

  ASSERT_EQ(first.scenes.size(), 1u);
  ASSERT_EQ(first.skipped.size(), 1u);
  EXPECT_NE(progress.str().find("warning: [2/2 absent] skipped: missing"), std::string::npos);
  const SceneResult& s = first.scenes[0];
  EXPECT_FALSE(s.referenceCached);
  EXPECT_EQ(s.cells, 8750u);
  EXPECT_TRUE(fs::exists(s.referencePath));
  ASSERT_EQ(s.modes.size(), 2u);  // the reference row and the reference as a mode
  EXPECT_TRUE(s.modes[0].isReference);
  const ModeResult& m = s.modes[1];
  ASSERT_EQ(m.status, "ok");
  EXPECT_EQ(m.timedFrames, 1);  // 2 frames: 1 warm-up + 1 timed
  EXPECT_EQ(m.error.rmse, 0.0);
  EXPECT_EQ(m.error.maxAbs, 0.0);
  EXPECT_EQ(m.error.fractionOver1_255, 0.0);
  EXPECT_GT(m.total.median, 0.0);
  EXPECT_GT(m.peakRssMiB, 0.0);
  ASSERT_FALSE(m.phases.empty());
  EXPECT_EQ(m.phases[0].name, "prepare");
  EXPECT_EQ(m.imageHash.size(), 16u);
  EXPECT_TRUE(m.sameImageAs.empty());

  // Second run: the reference comes from the cache and still matches exactly; a second,
  // identical mode is flagged as giving the same image.
  auto twice = modes;
  twice.push_back(modes[0]);
  twice.back().name = "reference-again";
  const BenchReport second = runBench(scenes, twice, config, table, progress);
  ASSERT_EQ(second.scenes.size(), 1u);
  EXPECT_TRUE(second.scenes[0].referenceCached);
  EXPECT_EQ(second.scenes[0].referenceHash, s.referenceHash);
  EXPECT_EQ(second.scenes[0].modes[1].error.rmse, 0.0);
  ASSERT_EQ(second.scenes[0].modes.size(), 3u);
  EXPECT_EQ(second.scenes[0].modes[2].sameImageAs, "reference");

  // CSV: a header and three rows; JSON: parses, with the figures in place.
  const std::string csv = resultsCsv(second);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_EQ(csv.rfind("scene,mode,is_reference,renderer,", 0), 0u);
  EXPECT_NE(csv.find("prepare_median_ms"), std::string::npos);
  const auto j = nlohmann::json::parse(resultsJson(second));
  ASSERT_EQ(j["scenes"].size(), 1u);
  EXPECT_EQ(j["scenes"][0]["modes"][1]["error"]["rmse"], 0.0);
  EXPECT_TRUE(j["scenes"][0]["modes"][1]["error"]["psnr_db"].is_null());  // +inf
  EXPECT_EQ(j["scenes"][0]["reference"]["cached"], true);
}

// "orbit": the frames alternate between two views and the last one is the scene's own, so
// the last image equals the reference exactly for an even and an odd frame count.
TEST(BenchRunTest, OrbitEndsOnTheScenesView) {
  registerReference();
  const fs::path dir = freshDir("bench-run-orbit");
  const fs::path sceneFile = dir / "scenes.json";
  std::ofstream(sceneFile) << R"({"defaults": {"size": [24, 24], "azimuth": 30}, "scenes": [
      {"name": "orbit", "mesh": ")" << PTVR_SOURCE_DIR << R"(/meshes/post.vtk", "orbit": 40}]})";
  const auto scenes = readSceneFile(sceneFile.string(), "");
  for (int frames : {2, 3}) {
    BenchConfig config;
    config.frames = frames;
    config.outDir = (dir / "out").string();
    config.referenceOptions.threads = 2;
    std::ostringstream table, progress;
    const BenchReport report = runBench(scenes, benchModes("reference"), config, table, progress);
    ASSERT_EQ(report.scenes.size(), 1u) << progress.str();
    ASSERT_EQ(report.scenes[0].modes.size(), 2u);
    const ModeResult& m = report.scenes[0].modes[1];
    ASSERT_EQ(m.status, "ok");
    EXPECT_EQ(m.timedFrames, frames - 1);
    EXPECT_EQ(m.error.rmse, 0.0) << frames << " frames";
    EXPECT_NE(table.str().find("views alternating 40 deg apart"), std::string::npos);
  }
}

// Issue #6: an iso-surface scene gets a reference of its own (another cache key) that the
// reference mode matches exactly; issue #8: a playback scene (a series of 3 steps as
// arrays of one file) played with the reference renderer, with and without prefetch,
// matches the reference of its last step exactly and reports the per-phase means and
// the rates, in CSV and JSON.
TEST(BenchRunTest, IsoAndPlaybackScenes) {
  registerReference();
  const fs::path dir = freshDir("bench-run-play");
  const std::string post = std::string(PTVR_SOURCE_DIR) + "/meshes/post.vtk";
  {
    ReadOptions ro;
    ro.arrays = {"Pressure"};
    TetMesh mesh = readMesh(post, ro);
    const std::vector<float> p = mesh.arrays.at(mesh.arrayIndex("Pressure")).values;
    mesh.arrays.clear();
    for (int k = 0; k < 3; ++k) {
      std::vector<float> v = p;
      for (auto& x : v) x *= 1.0f + 0.25f * float(k);
      mesh.arrays.push_back({"s_" + std::to_string(k), v});
    }
    writeVtu(mesh, (dir / "series.vtu").string());
  }
  const fs::path sceneFile = dir / "scenes.json";
  std::ofstream(sceneFile) << R"({"defaults": {"size": [24, 24], "azimuth": 30}, "scenes": [
      {"name": "plain", "mesh": ")" << post << R"(", "array": "Pressure"},
      {"name": "iso", "mesh": ")" << post << R"(", "array": "Pressure",
       "iso": [{"value": 1.0, "color": "orange", "opacity": 0.6}], "light": [1, 2, 30]},
      {"name": "play", "series": "series.vtu", "array": "s_*", "prefetch": [0, 1],
       "static_frames": 1}]})";
  const auto scenes = readSceneFile(sceneFile.string(), "");
  BenchConfig config;
  config.frames = 1;
  config.outDir = (dir / "out").string();
  config.referenceOptions.threads = 2;
  std::ostringstream table, progress;
  const BenchReport report = runBench(scenes, benchModes("reference"), config, table, progress);
  ASSERT_EQ(report.scenes.size(), 3u) << progress.str();

  const SceneResult& plain = report.scenes[0];
  const SceneResult& iso = report.scenes[1];
  EXPECT_NE(iso.referenceHash, plain.referenceHash);
  EXPECT_EQ(iso.iso, "1:#ff8000:0.6");
  ASSERT_EQ(iso.modes.size(), 2u);
  EXPECT_EQ(iso.modes[1].error.rmse, 0.0);
  EXPECT_NE(iso.modes[1].imageHash, plain.modes[1].imageHash);  // the surface shows

  const SceneResult& play = report.scenes[2];
  EXPECT_EQ(play.seriesSteps, 3u);
  EXPECT_EQ(play.referenceStep, 2u);
  EXPECT_EQ(play.array, "s_2");
  ASSERT_EQ(play.modes.size(), 3u);  // the reference row, prefetch 0 and 1
  for (std::size_t i = 1; i < 3; ++i) {
    const ModeResult& m = play.modes[i];
    SCOPED_TRACE(m.mode);
    ASSERT_EQ(m.status, "ok");
    ASSERT_TRUE(m.playback.has_value());
    const PlaybackResult& p = *m.playback;
    EXPECT_EQ(p.prefetch, i - 1);
    EXPECT_EQ(p.steps, 3u);
    EXPECT_EQ(p.rendered, 3u);
    EXPECT_EQ(p.failed, 0u);
    EXPECT_EQ(m.timedFrames, 2);  // the first frame is the warm-up
    EXPECT_GT(p.draw + p.other, 0.0);
    EXPECT_GT(p.frame, 0.0);
    EXPECT_GT(p.steadyRate, 0.0);
    EXPECT_GT(p.staticRate, 0.0);  // measured once per mode, shared by both rows
    EXPECT_GT(p.write, 0.0);
    EXPECT_EQ(m.error.rmse, 0.0);  // the last frame shows the last step's scalars
    EXPECT_TRUE(fs::exists(fs::path(config.outDir) / "frames" / "play" /
                           ("reference_prefetch" + std::to_string(i - 1)) / "0002.png"));
  }
  EXPECT_EQ(play.modes[1].mode, "reference/play/prefetch=0");
  EXPECT_EQ(play.modes[2].playback->staticRate, play.modes[1].playback->staticRate);
  EXPECT_NE(table.str().find("play/s"), std::string::npos);

  const std::string csv = resultsCsv(report);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",reference_hash,play_prefetch,"), std::string::npos);
  EXPECT_NE(header.find(",play_mean_io_wait_ms,"), std::string::npos);
  EXPECT_NE(header.find(",play_over_static,"), std::string::npos);
  EXPECT_NE(header.find(",io_wait_median_ms,"), std::string::npos);
  // Every row has as many fields as the header (no quoted commas in these rows).
  std::istringstream rows(csv);
  std::string line;
  const auto fields = [](const std::string& l) { return std::count(l.begin(), l.end(), ','); };
  while (std::getline(rows, line)) EXPECT_EQ(fields(line), fields(header)) << line;
  const auto j = nlohmann::json::parse(resultsJson(report));
  const auto& jp = j["scenes"][2];
  EXPECT_EQ(jp["series_steps"], 3);
  EXPECT_EQ(jp["reference"]["step"], 2);
  EXPECT_EQ(jp["modes"][1]["playback"]["prefetch"], 0);
  EXPECT_TRUE(jp["modes"][1]["playback"]["mean_ms"].contains("io wait"));
  EXPECT_GT(jp["modes"][1]["playback"]["play_over_static"].get<double>(), 0.0);
  EXPECT_EQ(j["scenes"][1]["iso"], "1:#ff8000:0.6");
  EXPECT_FALSE(j["scenes"][0].contains("playback"));
  EXPECT_FALSE(j["scenes"][0]["modes"][1].contains("playback"));
  // Without a playback row the CSV has no playback columns (files stay as they were).
  BenchReport still = report;
  still.scenes.resize(2);
  EXPECT_EQ(resultsCsv(still).find("play_"), std::string::npos);
}

namespace {

// The name the table's "viol." column used to read from a renderer's counters, though no
// renderer sets it. A renderer that did (or a typo that matched) must not change the column.
constexpr const char* kOldViolationCounter = "visibility violations";

// A CPU renderer that draws in a sorter's order (so the bench counts that order's
// violations) and reports a made-up violation count of its own.
class SortedStubRenderer : public Renderer {
public:
  std::string name() const override { return "sorted-stub"; }
  ImageRGBA render(const Scene& scene, FrameStats& stats) override {
    stats.addPhase("draw", 1e-6);
    stats.setCounter(kOldViolationCounter, 12345);
    return ImageRGBA(scene.width, scene.height);
  }
};

// The whitespace-separated fields of the table line that starts with `mode`.
std::vector<std::string> tableRow(const std::string& table, const std::string& mode) {
  std::istringstream lines(table);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream in(line);
    std::vector<std::string> fields;
    for (std::string f; in >> f;) fields.push_back(f);
    if (!fields.empty() && fields[0] == mode) return fields;
  }
  return {};
}

}  // namespace

// Issue #15: the "viol." column shows the bench's own count of the sorter's violations
// (ModeResult::benchViolations), the same number the CSV and JSON carry, and nothing a
// renderer reports. For a key sorter (radix) that count is that of countSorterViolations
// in the scene's view.
TEST(BenchRunTest, ViolationColumnIsTheBenchsCountForTheSorter) {
  registerReference();
  RendererRegistry::instance().add(
      "sorted-stub", "test: black image in a sorter's order",
      [](const RendererOptions&) { return std::make_unique<SortedStubRenderer>(); }, "radix");
  const fs::path dir = freshDir("bench-run-violations");
  const fs::path sceneFile = dir / "scenes.json";
  std::ofstream(sceneFile) << R"({"defaults": {"size": [16, 16]}, "scenes": [
      {"name": "post", "mesh": ")" << PTVR_SOURCE_DIR << R"(/meshes/post.vtk", "azimuth": 30,
       "elevation": 20}]})";
  const auto scenes = readSceneFile(sceneFile.string(), "");
  ASSERT_EQ(scenes.size(), 1u);

  BenchMode mode{"sorted-stub/radix", "sorted-stub", {}};
  mode.options.sorter = "radix";
  BenchConfig config;
  config.frames = 1;
  config.outDir = (dir / "out").string();
  config.referenceOptions.threads = 2;
  std::ostringstream table, progress;
  const BenchReport report = runBench(scenes, {mode}, config, table, progress);
  ASSERT_EQ(report.scenes.size(), 1u) << progress.str();
  ASSERT_EQ(report.scenes[0].modes.size(), 2u);
  const ModeResult& r = report.scenes[0].modes[1];
  ASSERT_EQ(r.status, "ok");

  const TetMesh mesh = scene::loadMesh(scenes[0].view.mesh, scene::ArraysNeeded::Mapped);
  const Scene scene = scene::makeScene(mesh, scenes[0].view);
  const auto expected = countSorterViolations("radix", mesh, sortViewFrom(scene.camera));
  ASSERT_TRUE(expected.has_value());
  EXPECT_EQ(r.benchViolations, double(expected->faces));

  // mode, median, min, max, warm-up, rmse, psnr, max abs, >1/255, viol., drawn, rss
  const auto row = tableRow(table.str(), mode.name);
  ASSERT_EQ(row.size(), 12u) << table.str();
  EXPECT_EQ(row[9], std::to_string(expected->faces)) << table.str();
  EXPECT_EQ(row[10], "-") << "the stub reports no cells drawn";
  // The reference row draws in no sorter's order.
  const auto ref = tableRow(table.str(), "=");
  ASSERT_EQ(ref.size(), 13u) << table.str();  // "= reference" is two fields
  EXPECT_EQ(ref[10], "-");
}

// --timing-only (tools/gpu-bench.sh): no reference is rendered, read or cached; the mode
// is timed and has no error, and the table has no reference row.
TEST(BenchRunTest, TimingOnlyRendersNoReference) {
  registerReference();
  const fs::path dir = freshDir("bench-run-timing-only");
  const fs::path sceneFile = dir / "scenes.json";
  std::ofstream(sceneFile) << R"({"defaults": {"size": [16, 16]}, "scenes": [
      {"name": "post", "mesh": ")" << PTVR_SOURCE_DIR << R"(/meshes/post.vtk"}]})";
  const auto scenes = readSceneFile(sceneFile.string(), "");
  BenchConfig config;
  config.frames = 2;
  config.outDir = (dir / "out").string();
  config.referenceOptions.threads = 2;
  config.timingOnly = true;
  std::ostringstream table, progress;
  const BenchReport report = runBench(scenes, benchModes("reference"), config, table, progress);
  ASSERT_EQ(report.scenes.size(), 1u) << progress.str();
  const SceneResult& s = report.scenes[0];
  ASSERT_EQ(s.modes.size(), 1u) << "the mode alone, no reference row";
  EXPECT_FALSE(s.modes[0].isReference);
  EXPECT_EQ(s.modes[0].status, "ok");
  EXPECT_EQ(s.modes[0].timedFrames, 1);
  EXPECT_FALSE(s.modes[0].hasError);
  EXPECT_EQ(progress.str().find("rendering the reference"), std::string::npos) << progress.str();
  EXPECT_TRUE(!fs::exists(fs::path(config.outDir) / "cache") || fs::is_empty(fs::path(config.outDir) / "cache"));
  EXPECT_EQ(tableRow(table.str(), "=").size(), 0u) << table.str();
}

// A ray caster's row is followed by how its rays walked (it has no sort to violate).
TEST(BenchRunTest, RaycastRowSaysHowTheRaysWalked) {
  registerReference();
  const fs::path dir = freshDir("bench-run-raycast");
  const fs::path sceneFile = dir / "scenes.json";
  std::ofstream(sceneFile) << R"({"defaults": {"size": [16, 16]}, "scenes": [
      {"name": "post", "mesh": ")" << PTVR_SOURCE_DIR << R"(/meshes/post.vtk", "azimuth": 30,
       "elevation": 20}]})";
  const auto scenes = readSceneFile(sceneFile.string(), "");
  const auto modes = selectModes("raycast/device=cpu/max-opacity=0.99/skip-empty=on");
  ASSERT_EQ(modes.size(), 1u);
  BenchConfig config;
  config.frames = 1;
  config.outDir = (dir / "out").string();
  config.referenceOptions.threads = 2;
  std::ostringstream table, progress;
  const BenchReport report = runBench(scenes, modes, config, table, progress);
  ASSERT_EQ(report.scenes.size(), 1u) << progress.str();
  ASSERT_EQ(report.scenes[0].modes.size(), 2u);
  const ModeResult& r = report.scenes[0].modes[1];
  ASSERT_EQ(r.status, "ok");
  double rays = -1;
  for (const auto& [k, v] : r.counters)
    if (k == "rays") rays = v;
  EXPECT_EQ(rays, 256);
  EXPECT_NE(table.str().find("steps per ray ("), std::string::npos) << table.str();
  EXPECT_NE(table.str().find("boundary re-entries, "), std::string::npos) << table.str();
  EXPECT_NE(table.str().find(" of 256 rays terminated early"), std::string::npos) << table.str();
}
