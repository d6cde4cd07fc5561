// play/Player and play/Prefetcher: frame k of a played series is bit-identical to a single
// render of step k with the same renderer; missing and corrupt steps are skipped (or stop
// the playback) without losing the other frames; a topology change mid-series uploads
// the new mesh. Built twice: with the CPU reference renderer (label cpu) and with HAPT
// (label gl), chosen by PTVR_PLAY_RENDERER.
#include <filesystem>
#include <map>
#include <mutex>

#include <gtest/gtest.h>

#include "core/Error.h"
#include "io/MeshReader.h"
#include "io/Series.h"
#include "play/Player.h"
#include "play/Prefetcher.h"
#include "play/RangeScan.h"
#include "render/Renderer.h"
#include "renderers/Builtin.h"
#include "SeriesFiles.h"

#ifndef PTVR_PLAY_RENDERER
#define PTVR_PLAY_RENDERER "reference"
#endif

namespace ptvr {
namespace {

namespace fs = std::filesystem;
using test::scratchDir;
using test::writeSeries;

std::unique_ptr<Renderer> makeRenderer() {
  registerBuiltinRenderers();
  return RendererRegistry::instance().create(PTVR_PLAY_RENDERER, {});
}

// Collects the frames the player hands on (from the writer thread).
struct Frames {
  std::mutex mutex;
  std::map<std::size_t, ImageRGBA> images;
  FrameSink sink() {
    return [this](const FrameRecord& f, const ImageRGBA& image) {
      std::lock_guard lock(mutex);
      images[f.step] = image;
    };
  }
};

SeriesOptions wave() {
  SeriesOptions o;
  o.array = "wave";
  return o;
}

// A single render of `path` with a fresh renderer (a renderer keyed on the mesh's address
// could mistake one freshly read mesh for another) and the given view.
ImageRGBA renderFile(const std::string& path, const Scene& view) {
  const TetMesh mesh = readMesh(path);
  Scene s = view;
  s.mesh = &mesh;
  s.array = mesh.arrayIndex("wave");
  FrameStats stats;
  return makeRenderer()->render(s, stats);
}

void expectSameImage(const ImageRGBA& a, const ImageRGBA& b, const std::string& what) {
  ASSERT_EQ(a.width, b.width) << what;
  ASSERT_EQ(a.height, b.height) << what;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) differ += a.pixels[i] != b.pixels[i];
  EXPECT_EQ(differ, 0u) << what << ": " << differ << " of " << a.pixels.size() << " channel values differ";
  float sum = 0;
  for (float v : a.pixels) sum += v;
  EXPECT_GT(sum, 0.f) << what << ": the image is empty";
}

std::vector<std::size_t> allSteps(const Series& s) {
  std::vector<std::size_t> v(s.size());
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = k;
  return v;
}

TEST(Player, FrameKEqualsASingleRenderOfStepK) {
  const auto dir = scratchDir();
  const auto paths = writeSeries(dir, 4);
  const Series series = Series::open((dir / "series.pvd").string(), wave());
  auto renderer = makeRenderer();
  const Scene view = test::testScene(series.base(), 0);
  for (std::size_t prefetch : {std::size_t(0), std::size_t(2)}) {
    PlayerConfig config;
    config.prefetch = prefetch;
    Player player(series, *renderer, view, config);
    Frames frames;
    const PlayReport r = player.play(allSteps(series), frames.sink());
    EXPECT_EQ(r.rendered(), 4u);
    EXPECT_EQ(r.written(), 4u);
    EXPECT_EQ(r.failed(), 0u);
    EXPECT_EQ(r.topologyChanges, 0u);
    for (std::size_t k = 0; k < 4; ++k)
      expectSameImage(frames.images.at(k), renderFile(paths[k], view),
                      "prefetch " + std::to_string(prefetch) + ", step " + std::to_string(k));
    // The steps differ, so the test would notice frames that did not change.
    EXPECT_NE(frames.images.at(0).pixels, frames.images.at(3).pixels);
  }
}

TEST(Player, EveryOtherStepAndScalarsOnly) {
  const auto dir = scratchDir();
  const auto paths = writeSeries(dir, 5);
  const Series series = Series::open((dir / "series.pvd").string(), wave());
  auto renderer = makeRenderer();
  const Scene view = test::testScene(series.base(), 0);
  Player player(series, *renderer, view);
  Frames frames;
  const PlayReport r = player.play({4, 2, 0}, frames.sink());
  ASSERT_EQ(r.frames.size(), 3u);
  EXPECT_EQ(r.frames[0].step, 4u);
  for (const auto& f : r.frames) EXPECT_FALSE(f.topologyChange);
  expectSameImage(frames.images.at(2), renderFile(paths[2], view), "step 2");
  // The same mesh object all along: the player only swapped its scalars.
  EXPECT_EQ(player.mesh().arrays.size(), 1u);
  EXPECT_EQ(player.mesh().arrays[0].values, test::seriesMesh(4, 0).arrays[1].values);
}

TEST(Player, MissingAndCorruptStepsAreSkippedAndTheOthersWritten) {
  const auto dir = scratchDir();
  const auto paths = writeSeries(dir, 5);
  fs::remove(paths[1]);
  test::writeText(paths[3], "garbage, not a vtu file");
  const Series series = Series::open((dir / "series.pvd").string(), wave());
  auto renderer = makeRenderer();
  const Scene view = test::testScene(series.base(), 0);
  Player player(series, *renderer, view);
  Frames frames;
  std::vector<std::size_t> seen;
  const PlayReport r = player.play(allSteps(series), frames.sink(),
                                   [&](const FrameRecord& f) { seen.push_back(f.step); });
  EXPECT_EQ(seen, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_FALSE(r.stopped);
  EXPECT_EQ(r.written(), 3u);
  EXPECT_EQ(r.failed(), 2u);
  EXPECT_NE(r.frames[1].error.find("step 1 (t = 0.5)"), std::string::npos) << r.frames[1].error;
  EXPECT_NE(r.frames[1].error.find("no such file"), std::string::npos) << r.frames[1].error;
  EXPECT_NE(r.frames[3].error.find("step_0003.vtu"), std::string::npos) << r.frames[3].error;
  EXPECT_EQ(frames.images.count(1) + frames.images.count(3), 0u);
  for (std::size_t k : {0u, 2u, 4u}) expectSameImage(frames.images.at(k), renderFile(paths[k], view), "step " + std::to_string(k));
}

TEST(Player, StopOnErrorKeepsTheFramesBefore) {
  const auto dir = scratchDir();
  const auto paths = writeSeries(dir, 4);
  fs::remove(paths[2]);
  const Series series = Series::open((dir / "series.pvd").string(), wave());
  auto renderer = makeRenderer();
  PlayerConfig config;
  config.onError = OnError::Stop;
  Player player(series, *renderer, test::testScene(series.base(), 0), config);
  Frames frames;
  const PlayReport r = player.play(allSteps(series), frames.sink());
  EXPECT_TRUE(r.stopped);
  ASSERT_EQ(r.frames.size(), 3u);
  EXPECT_EQ(r.written(), 2u);
  EXPECT_EQ(frames.images.size(), 2u);
  EXPECT_FALSE(r.frames[2].error.empty());
}

// Players that play together (MPI ranks) skip a step another of them could not read, and
// stop there together with --on-error stop: agreeOnStep stands in for the other ranks.
TEST(Player, AStepAnotherPlayerCouldNotReadIsSkippedHereToo) {
  const auto dir = scratchDir();
  writeSeries(dir, 4);
  const Series series = Series::open((dir / "series.pvd").string(), wave());
  auto renderer = makeRenderer();
  for (const OnError onError : {OnError::Skip, OnError::Stop}) {
    PlayerConfig config;
    config.onError = onError;
    std::size_t asked = 0;
    config.agreeOnStep = [&asked](const std::string& mine) {
      EXPECT_EQ(mine, "") << "every step loads here";
      return asked++ == 1 ? std::string("rank 3: readMesh: step_1.vtu: no such file") : std::string();
    };
    Player player(series, *renderer, test::testScene(series.base(), 0), config);
    Frames frames;
    const PlayReport r = player.play(allSteps(series), frames.sink());
    EXPECT_EQ(r.frames[1].error, "rank 3: readMesh: step_1.vtu: no such file");
    EXPECT_FALSE(r.frames[1].rendered);
    if (onError == OnError::Skip) {
      EXPECT_EQ(r.written(), 3u);
      EXPECT_EQ(asked, 4u);
    } else {
      EXPECT_TRUE(r.stopped);
      EXPECT_EQ(r.written(), 1u);
      EXPECT_EQ(asked, 2u);
    }
  }
}

TEST(Player, AFrameThatCannotBeWrittenIsReported) {
  const auto dir = scratchDir();
  writeSeries(dir, 3);
  const Series series = Series::open((dir / "series.pvd").string(), wave());
  auto renderer = makeRenderer();
  Player player(series, *renderer, test::testScene(series.base(), 0));
  const PlayReport r = player.play(allSteps(series), [](const FrameRecord& f, const ImageRGBA&) {
    if (f.step == 1) throw Error("disk full");
  });
  EXPECT_EQ(r.written(), 2u);
  EXPECT_TRUE(r.frames[1].rendered);
  EXPECT_FALSE(r.frames[1].written);
  EXPECT_EQ(r.frames[1].error, "disk full");
}

TEST(Player, TopologyChangeMidSeries) {
  const auto dir = scratchDir();
  // Steps 0-1 on the whole grid, 2-3 without its last layer of cubes, 4 whole again.
  std::vector<std::string> paths;
  std::string pvd = "<VTKFile type=\"Collection\"><Collection>\n";
  for (int k = 0; k < 5; ++k) {
    paths.push_back((dir / ("t" + std::to_string(k) + ".vtu")).string());
    writeVtu(test::seriesMesh(4, k, k == 2 || k == 3), paths.back());
    pvd += "<DataSet timestep=\"" + std::to_string(k) + "\" file=\"t" + std::to_string(k) + ".vtu\"/>\n";
  }
  test::writeText(dir / "s.pvd", pvd + "</Collection></VTKFile>\n");
  const Series series = Series::open((dir / "s.pvd").string(), wave());
  auto renderer = makeRenderer();
  const Scene view = test::testScene(series.base(), 0);
  Player player(series, *renderer, view);
  Frames frames;
  const PlayReport r = player.play(allSteps(series), frames.sink());
  ASSERT_EQ(r.rendered(), 5u);
  EXPECT_EQ(r.topologyChanges, 2u);
  EXPECT_FALSE(r.frames[1].topologyChange);
  EXPECT_TRUE(r.frames[2].topologyChange);
  EXPECT_NE(r.frames[2].note.find("everything uploaded again"), std::string::npos) << r.frames[2].note;
  EXPECT_FALSE(r.frames[3].topologyChange);
  EXPECT_TRUE(r.frames[4].topologyChange);
  for (std::size_t k = 0; k < 5; ++k)
    expectSameImage(frames.images.at(k), renderFile(paths[k], view), "step " + std::to_string(k));
  EXPECT_NE(frames.images.at(2).pixels, frames.images.at(1).pixels);
}

TEST(Player, ArrayGlobSeries) {
  const auto dir = scratchDir();
  TetMesh m = test::seriesMesh(4, 0);
  m.arrays.clear();
  for (int k = 0; k < 3; ++k) m.arrays.push_back({"wave_" + std::to_string(k), test::seriesMesh(4, k).arrays[1].values});
  writeVtu(m, (dir / "all.vtu").string());
  const auto paths = writeSeries(dir, 3);
  SeriesOptions o;
  o.array = "wave_*";
  const Series series = Series::open((dir / "all.vtu").string(), o);
  auto renderer = makeRenderer();
  const Scene view = test::testScene(series.base(), 0);
  Player player(series, *renderer, view);
  Frames frames;
  const PlayReport r = player.play(allSteps(series), frames.sink());
  EXPECT_EQ(r.written(), 3u);
  for (std::size_t k = 0; k < 3; ++k)
    expectSameImage(frames.images.at(k), renderFile(paths[k], view), "array wave_" + std::to_string(k));
}

TEST(Prefetcher, BoundedQueueInOrder) {
  const auto dir = scratchDir();
  writeSeries(dir, 6);
  const Series series = Series::open((dir / "series.pvd").string(), wave());
  const std::size_t stepBytes = series.base().vertexCount() * sizeof(float);
  Prefetcher p(series, {5, 0, 3, 1}, 2);
  std::vector<std::size_t> got;
  while (auto item = p.next()) {
    ASSERT_TRUE(item->data) << item->error;
    got.push_back(item->step);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // let the reader fill up
  }
  EXPECT_EQ(got, (std::vector<std::size_t>{5, 0, 3, 1}));
  EXPECT_LE(p.peakQueued(), 2u);
  EXPECT_GE(p.peakQueued(), 1u);
  EXPECT_LE(p.peakBytes(), 3 * stepBytes);
  EXPECT_FALSE(p.next());
}

TEST(Prefetcher, StopsEarlyWithoutHanging) {
  const auto dir = scratchDir();
  writeSeries(dir, 6);
  const Series series = Series::open((dir / "series.pvd").string(), wave());
  Prefetcher p(series, {0, 1, 2, 3, 4, 5}, 1);
  EXPECT_TRUE(p.next());
}  // the destructor stops the reader that waits for room

TEST(RangeScan, MinMaxOverTheSteps) {
  const auto dir = scratchDir();
  const auto paths = writeSeries(dir, 3);
  fs::remove(paths[1]);
  const Series series = Series::open((dir / "series.pvd").string(), wave());
  std::size_t calls = 0;
  const RangeScan r = scanSeriesRange(series, {0, 1, 2}, [&](std::size_t, std::size_t total) {
    ++calls;
    EXPECT_EQ(total, 3u);
  });
  EXPECT_EQ(calls, 3u);
  EXPECT_EQ(r.scanned, 2u);
  ASSERT_EQ(r.errors.size(), 1u);
  float lo = 1e9f, hi = -1e9f;
  for (int k : {0, 2}) {
    const TetMesh m = test::seriesMesh(4, k);
    for (float v : m.arrays[1].values) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  EXPECT_EQ(r.range.lo, lo);
  EXPECT_EQ(r.range.hi, hi);
}

}  // namespace
}  // namespace ptvr
