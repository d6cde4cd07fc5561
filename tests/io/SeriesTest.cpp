// io/Series: .pvd, numbered and array-glob series, topology detection, missing and
// corrupt steps. Its parts have their own tests beside this one (PvdScannerTest.cpp,
// FilePatternTest.cpp, VtuAppendedDataTest.cpp) and tests/core/GlobTest.cpp.
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "core/Error.h"
#include "io/MeshReader.h"
#include "io/Series.h"
#include "SeriesFiles.h"
#include "TestFiles.h"

namespace ptvr {
namespace {

namespace fs = std::filesystem;
SeriesOptions wave() {
  SeriesOptions o;
  o.array = "wave";
  return o;
}
using test::scratchDir;
using test::writeSeries;
using test::writeText;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Series, PvdSameTopologyGivesScalarsOnly) {
  const auto dir = scratchDir();
  writeSeries(dir, 4);
  SeriesOptions o;
  o.array = "wave";
  const Series s = Series::open((dir / "series.pvd").string(), o);
  EXPECT_EQ(s.kind(), Series::Kind::Collection);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s.times(), (std::vector<double>{0, 0.5, 1, 1.5}));
  EXPECT_EQ(s.base().arrays.size(), 1u);
  EXPECT_EQ(s.base().arrays[0].name, "wave");
  for (std::size_t k = 0; k < 4; ++k) {
    const StepData d = s.loadStep(k);
    EXPECT_FALSE(d.mesh) << "step " << k;
    // The topology is stored as in step 0's file: only the scalar block was decoded.
    EXPECT_TRUE(d.scalarsOnly) << "step " << k;
    EXPECT_EQ(d.scalars.values, test::seriesMesh(4, int(k)).arrays[1].values) << "step " << k;
    EXPECT_EQ(d.scalars.values, readMesh(s.step(k).path).arrays[1].values) << "step " << k;
    EXPECT_EQ(d.bytes(), d.scalars.values.size() * sizeof(float));
  }
}

TEST(Series, FirstArrayByDefault) {
  const auto dir = scratchDir();
  writeSeries(dir, 2);
  const Series s = Series::open((dir / "series.pvd").string());
  EXPECT_EQ(s.step(1).array, "other");
  EXPECT_EQ(s.loadStep(1).scalars.name, "other");
}

TEST(Series, TopologyChangeGivesTheWholeMesh) {
  const auto dir = scratchDir();
  writeSeries(dir, 4, 4, /*cutFrom=*/2);
  SeriesOptions o;
  o.array = "wave";
  const Series s = Series::open((dir / "series.pvd").string(), o);
  EXPECT_FALSE(s.loadStep(1).mesh);
  const StepData d = s.loadStep(2);
  ASSERT_TRUE(d.mesh);
  EXPECT_FALSE(d.scalarsOnly);
  EXPECT_EQ(d.mesh->cellCount(), test::seriesMesh(4, 2, true).cellCount());
  EXPECT_LT(d.mesh->cellCount(), s.base().cellCount());
  EXPECT_FALSE(d.topology == s.baseTopology());
  ASSERT_EQ(d.mesh->arrays.size(), 1u);
  EXPECT_EQ(d.mesh->arrays[0].values, d.scalars.values);
  EXPECT_GT(d.bytes(), d.scalars.values.size() * sizeof(float));
}

TEST(Series, SameCountsOtherPositionsIsAnotherTopology) {
  TetMesh a = test::seriesMesh(3, 0), b = a;
  EXPECT_TRUE(topologyKey(a) == topologyKey(b));
  EXPECT_TRUE(sameTopology(a, b));
  b.positions[5].x += 1e-3f;
  EXPECT_FALSE(topologyKey(a) == topologyKey(b));
  EXPECT_FALSE(sameTopology(a, b));
  b = a;
  std::swap(b.tets[3][1], b.tets[3][2]);
  EXPECT_FALSE(topologyKey(a) == topologyKey(b));
  EXPECT_FALSE(sameTopology(a, b));
}

TEST(Series, MissingAndCorruptStepsNameTheStepAndFile) {
  const auto dir = scratchDir();
  const auto paths = writeSeries(dir, 4);
  fs::remove(paths[1]);
  writeText(paths[2], "<VTKFile type=\"UnstructuredGrid\"> truncated");
  const Series s = Series::open((dir / "series.pvd").string());
  EXPECT_EQ(errorOf([&] { s.loadStep(1); }),
            "Series::loadStep: step 1 (t = 0.5): " + paths[1] + ": no such file");
  const std::string corrupt = errorOf([&] { s.loadStep(2); });
  EXPECT_EQ(corrupt.rfind("Series::loadStep: step 2 (t = 1): ", 0), 0u) << corrupt;
  EXPECT_NE(corrupt.find("step_0002.vtu"), std::string::npos) << corrupt;
  EXPECT_NO_THROW(s.loadStep(3));
}

TEST(Series, ADamagedScalarBlockFallsBackToTheReader) {
  const auto dir = scratchDir();
  const auto paths = writeSeries(dir, 2);
  // Damage the block of the mapped array: the step must fail with the reader's message
  // (or load what readMesh gives), never come out silently different.
  std::string bytes;
  {
    std::ifstream in(paths[1], std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t name = bytes.find("Name=\"wave\"");
  const std::size_t offset = bytes.find("offset=\"", name) + 8;
  const std::size_t at = bytes.find("_", bytes.find("<AppendedData")) + 1 + std::stoull(bytes.substr(offset)) + 40;
  ASSERT_LT(at, bytes.size());
  bytes[at] = char(~bytes[at]);
  test::writeText(paths[1], bytes);
  const Series s = Series::open((dir / "series.pvd").string(), wave());
  std::string error;
  StepData d;
  try {
    d = s.loadStep(1);
  } catch (const Error& e) {
    error = e.what();
  }
  if (error.empty()) {
    EXPECT_FALSE(d.scalarsOnly);
    EXPECT_EQ(d.scalars.values, readMesh(paths[1]).arrays[1].values);
  } else {
    EXPECT_NE(error.find("step 1"), std::string::npos) << error;
  }
}

TEST(Series, BaseIsTheFirstStepThatLoads) {
  const auto dir = scratchDir();
  const auto paths = writeSeries(dir, 3);
  fs::remove(paths[0]);
  const Series s = Series::open((dir / "series.pvd").string());
  EXPECT_EQ(s.baseStep(), 1u);
  ASSERT_EQ(s.notes().size(), 1u);
  EXPECT_NE(s.notes()[0].find("could not read step 0"), std::string::npos) << s.notes()[0];
}

TEST(Series, PrintfPatternWithAHole) {
  const auto dir = scratchDir();
  const auto paths = writeSeries(dir, 5);
  fs::remove(paths[3]);
  SeriesOptions o;
  o.array = "wave";
  const Series s = Series::open((dir / "step_%04d.vtu").string(), o);
  EXPECT_EQ(s.kind(), Series::Kind::Numbered);
  ASSERT_EQ(s.size(), 5u);  // the hole stays a step: it is reported when loaded
  EXPECT_EQ(s.step(3).path, paths[3]);
  ASSERT_EQ(s.notes().size(), 1u);
  EXPECT_NE(s.notes()[0].find("1 missing file(s)"), std::string::npos) << s.notes()[0];
  EXPECT_NE(errorOf([&] { s.loadStep(3); }).find("no such file"), std::string::npos);
  EXPECT_EQ(s.loadStep(4).scalars.values, test::seriesMesh(4, 4).arrays[1].values);
}

TEST(Series, NumberedSiblingsOfAPathWithDigits) {
  const auto dir = scratchDir();
  const auto paths = writeSeries(dir, 3);
  writeText(dir / "step_0001_old.vtu", "not part of the series");
  const Series s = Series::open(paths[0]);
  EXPECT_EQ(s.kind(), Series::Kind::Numbered);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.step(2).path, paths[2]);
  EXPECT_DOUBLE_EQ(s.step(2).time, 2.0);
}

TEST(Series, PatternThatMatchesNothing) {
  const auto dir = scratchDir();
  EXPECT_NE(errorOf([&] { Series::open((dir / "none_%03d.vtu").string()); }).find("no file matches the pattern"),
            std::string::npos);
}

TEST(Series, ArrayGlobOverOneFile) {
  const auto dir = scratchDir();
  TetMesh m = test::seriesMesh(3, 0);
  m.arrays.clear();
  for (int k : {10, 2, 1})
    m.arrays.push_back({"temp_" + std::to_string(k), std::vector<float>(m.vertexCount(), float(k))});
  m.arrays.push_back({"pressure", std::vector<float>(m.vertexCount(), -1.f)});
  writeVtu(m, (dir / "all.vtu").string());
  SeriesOptions o;
  o.array = "temp_*";
  const Series s = Series::open((dir / "all.vtu").string(), o);
  EXPECT_EQ(s.kind(), Series::Kind::ArrayGlob);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.step(0).array, "temp_1");
  EXPECT_EQ(s.step(1).array, "temp_2");
  EXPECT_EQ(s.step(2).array, "temp_10");
  const StepData d = s.loadStep(2);
  EXPECT_FALSE(d.mesh);
  EXPECT_EQ(d.scalars.values, std::vector<float>(m.vertexCount(), 10.f));
  o.array = "nope_*";
  EXPECT_EQ(errorOf([&] { Series::open((dir / "all.vtu").string(), o); }),
            "Series::open: " + (dir / "all.vtu").string() +
                ": no point array matches 'nope_*'; the file has: temp_10, temp_2, temp_1, pressure");
}

TEST(Series, OneFileIsOneStep) {
  const Series s = Series::open(std::string(PTVR_SOURCE_DIR) + "/meshes/post.vtk");
  EXPECT_EQ(s.kind(), Series::Kind::Single);
  EXPECT_EQ(s.size(), 1u);
  EXPECT_EQ(s.base().cellCount(), 8750u);
  EXPECT_EQ(s.loadStep(0).scalars.name, "Pressure");
}

TEST(Series, ConcurrentLoadsAreSafe) {
  const auto dir = scratchDir();
  writeSeries(dir, 4);
  const Series s = Series::open((dir / "series.pvd").string());
  std::vector<std::thread> threads;
  std::atomic<int> ok{0};
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t k = 0; k < 4; ++k)
        if (s.loadStep((k + std::size_t(t)) % 4).scalars.values.size() == s.base().vertexCount()) ++ok;
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(ok, 16);
}

}  // namespace
}  // namespace ptvr
