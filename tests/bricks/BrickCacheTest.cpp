// bricks/BrickCache.h: a written cache reads back as the partition it was written from,
// brick for brick (positions, cells, adjacency, arrays), and is refused, with the reason,
// when it is absent, incomplete, stale (source, reader options, budget, array, version),
// truncated or corrupt; a write that fails (a file-size limit standing in for a full
// disk) leaves nothing under the cache's name; bricks/BrickPrefetch.h reads in order, at
// most `ahead` untaken, passes over what it is told to, and hands on a load's error.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <cmath>
#include <memory>
#include <mutex>
#include <thread>

#include <xxhash.h>

#include "BrickChecks.h"
#include "bricks/BrickCache.h"
#include "bricks/BrickPartition.h"
#include "bricks/BrickPrefetch.h"
#include "../common/Scratch.h"
#include "core/Error.h"

namespace ptvr::bricks {
namespace {

namespace fs = std::filesystem;

struct Written {
  std::shared_ptr<const TetMesh> mesh;
  BrickPartition partition;
  CacheKey key;
  std::string dir;
};

CacheKey keyFor(std::size_t cells) {
  CacheKey k;
  k.source = {"/data/turned.vtu", 123456, 1700000000123456789};
  k.budget.brickCells = cells;
  return k;
}

Written writeTurnedGrid(const fs::path& scratch, std::size_t cells = 300) {
  Written w;
  auto m = std::make_shared<TetMesh>(test::turnedGrid(6));
  m->arrays.push_back({"second", std::vector<float>(m->vertexCount(), 0.f), 0});
  for (std::size_t v = 0; v < m->vertexCount(); ++v) m->arrays[1].values[v] = float(v) * 0.5f;
  w.mesh = m;
  w.partition = partitionMesh(w.mesh, makeBudget({cells, std::nullopt}));
  w.key = keyFor(cells);
  w.dir = (scratch / "cache").string();
  writeBrickCache(w.partition, summarize(*w.mesh), w.key, w.dir);
  return w;
}

void flipByte(const std::string& path, std::size_t at) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(std::streamoff(at));
  char c = 0;
  f.get(c);
  f.seekp(std::streamoff(at));
  f.put(char(c ^ 0x5a));
}

TEST(BrickCache, ReadsBackThePartitionBrickForBrick) {
  const Written w = writeTurnedGrid(test::scratchDirFor("bricks"));
  ASSERT_GT(w.partition.bricks.size(), 2u);
  const auto opened = BrickCache::open(w.dir, w.key, "");
  ASSERT_TRUE(opened.cache) << opened.whyNot;
  const BrickPartition& p = *opened.partition;
  EXPECT_EQ(p.store.get(), opened.cache.get());
  EXPECT_EQ(p.origin, w.partition.origin);
  ASSERT_EQ(p.nodes.size(), w.partition.nodes.size());
  for (std::size_t i = 0; i < p.nodes.size(); ++i) {
    EXPECT_EQ(p.nodes[i].axis, w.partition.nodes[i].axis);
    EXPECT_EQ(p.nodes[i].split, w.partition.nodes[i].split);
    EXPECT_EQ(p.nodes[i].brick, w.partition.nodes[i].brick);
  }
  EXPECT_EQ(p.stats.cellsAdded(), w.partition.stats.cellsAdded());
  const MeshSummary& s = opened.cache->summary();
  EXPECT_EQ(s.cells, w.mesh->cellCount());
  EXPECT_EQ(s.arrays, (std::vector<std::string>{w.mesh->arrays[0].name, "second"}));
  EXPECT_EQ(s.ranges[1].hi, w.mesh->range(1).hi);
  EXPECT_EQ(s.bounds.lo, w.mesh->bounds().lo);
  ASSERT_EQ(p.bricks.size(), w.partition.bricks.size());
  for (std::size_t b = 0; b < p.bricks.size(); ++b) {
    const TetMesh& want = *w.partition.bricks[b].mesh;
    EXPECT_EQ(p.bricks[b].mesh, nullptr) << "bricks stay on disk until loaded";
    EXPECT_EQ(p.bricks[b].lo, w.partition.bricks[b].lo);
    EXPECT_EQ(p.bricks[b].cells, want.cellCount());
    const std::shared_ptr<const TetMesh> got = p.mesh(b);
    EXPECT_EQ(got->origin, want.origin);
    EXPECT_EQ(got->positions, want.positions) << "brick " << b;
    EXPECT_EQ(got->tets, want.tets) << "brick " << b;
    ASSERT_EQ(got->arrays.size(), 2u);
    EXPECT_EQ(got->arrays[0].values, want.arrays[0].values);
    EXPECT_EQ(got->arrays[1].values, want.arrays[1].values);
    EXPECT_EQ(got->neighbors(), want.neighbors()) << "the adjacency is the stored one";
    ASSERT_EQ(got->boundaryFaces().size(), want.boundaryFaces().size());
    for (std::size_t f = 0; f < want.boundaryFaces().size(); ++f) {
      EXPECT_EQ(got->boundaryFaces()[f].cell, want.boundaryFaces()[f].cell);
      EXPECT_EQ(got->boundaryFaces()[f].face, want.boundaryFaces()[f].face);
    }
    // What load() reads: positions, cells, adjacency and the two arrays, raw.
    EXPECT_EQ(opened.cache->bytes(b), want.vertexCount() * (12 + 2 * 4) + want.cellCount() * (16 + 16));
  }
  // Nothing is left beside it.
  for (const auto& e : fs::directory_iterator(fs::path(w.dir).parent_path()))
    EXPECT_EQ(e.path().filename(), "cache") << "left behind: " << e.path();
}

TEST(BrickCache, AnArrayAndABudgetAsked) {
  const Written w = writeTurnedGrid(test::scratchDirFor("bricks"));
  EXPECT_TRUE(BrickCache::open(w.dir, w.key, "second").cache);
  const auto missing = BrickCache::open(w.dir, w.key, "pressure");
  EXPECT_FALSE(missing.cache);
  EXPECT_NE(missing.whyNot.find("stale: it holds the point arrays"), std::string::npos) << missing.whyNot;
  EXPECT_NE(missing.whyNot.find("not 'pressure'"), std::string::npos) << missing.whyNot;
  // No budget asked: the cache's stands.
  CacheKey noBudget = w.key;
  noBudget.budget = {};
  const auto any = BrickCache::open(w.dir, noBudget, "");
  ASSERT_TRUE(any.cache) << any.whyNot;
  EXPECT_EQ(any.cache->budget().brickCells, std::optional<std::size_t>(300));
  CacheKey other = w.key;
  other.budget.brickCells = 301;
  const auto differs = BrickCache::open(w.dir, other, "");
  EXPECT_EQ(differs.whyNot, "stale: it was cut with --brick-cells 300, not --brick-cells 301");
  ASSERT_TRUE(differs.cutWith) << "a readable manifest says what it was cut with";
  EXPECT_EQ(differs.cutWith->brickCells, std::optional<std::size_t>(300));
}

TEST(BrickCache, TheSameBytesWrittenAnotherWayAreTheSameBudget) {
  const fs::path scratch = test::scratchDirFor("bricks");
  auto m = std::make_shared<const TetMesh>(test::turnedGrid(5));
  const BrickPartition p = partitionMesh(m, makeBudget({std::nullopt, "32K"}));
  CacheKey k = keyFor(1);
  k.budget = {std::nullopt, "32K"};
  writeBrickCache(p, summarize(*m), k, (scratch / "c").string());
  k.budget.gpuMemory = "32KiB";
  EXPECT_TRUE(BrickCache::open((scratch / "c").string(), k, "").cache);
  k.budget.gpuMemory = "33K";
  EXPECT_FALSE(BrickCache::open((scratch / "c").string(), k, "").cache);
}

TEST(BrickCache, StaleWhenTheSourceOrItsReaderOptionsChanged) {
  const Written w = writeTurnedGrid(test::scratchDirFor("bricks"));
  const auto whyNot = [&](auto change) {
    CacheKey k = w.key;
    change(k);
    return BrickCache::open(w.dir, k, "").whyNot;
  };
  EXPECT_EQ(whyNot([](CacheKey& k) { k.source.mtimeNs += 1; }),
            "stale: /data/turned.vtu changed since the cache was made (size or modification time)");
  EXPECT_EQ(whyNot([](CacheKey& k) { k.source.size += 1; }),
            "stale: /data/turned.vtu changed since the cache was made (size or modification time)");
  EXPECT_EQ(whyNot([](CacheKey& k) { k.source.path = "/data/other.vtu"; }),
            "stale: it was made from /data/turned.vtu, not /data/other.vtu");
  EXPECT_EQ(whyNot([](CacheKey& k) { k.timeStep = 3; }), "stale: it holds time step 0");
  EXPECT_EQ(whyNot([](CacheKey& k) { k.format = "vtk"; }), "stale: it was read with --format ''");
  EXPECT_EQ(whyNot([](CacheKey& k) { k.sanitize = true; }), "stale: it was read with --sanitize off");
}

TEST(BrickCache, AbsentIncompleteTruncatedOrCorruptIsRefusedWithTheReason) {
  const fs::path scratch = test::scratchDirFor("bricks");
  const Written w = writeTurnedGrid(scratch);
  const std::string data = w.dir + "/bricks.bin", manifest = w.dir + "/manifest.json";
  const auto why = [&] { return BrickCache::open(w.dir, w.key, "").whyNot; };
  EXPECT_EQ(BrickCache::open((scratch / "nothing").string(), w.key, "").whyNot, "absent");

  // A byte of the last brick changed.
  const std::size_t size = fs::file_size(data);
  flipByte(data, size - 100);
  EXPECT_NE(why().find("corrupt: brick " + std::to_string(w.partition.bricks.size() - 1)), std::string::npos) << why();
  flipByte(data, size - 100);
  EXPECT_EQ(why(), "");

  fs::resize_file(data, size - 1);
  EXPECT_NE(why().find("truncated: " + data + " has " + std::to_string(size - 1) + " bytes"), std::string::npos)
      << why();
  fs::resize_file(data, size + 64);
  EXPECT_NE(why().find("truncated:"), std::string::npos) << why();
  fs::resize_file(data, size);

  // The manifest: a value edited, its checksum line cut off, the file gone.
  std::string text;
  {
    std::ifstream in(manifest, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::string edited = text;
  edited.replace(edited.find("\"cells\": "), 9, "\"cells\":  ");
  test::writeFile(manifest, edited);
  EXPECT_EQ(why(), "corrupt: " + manifest + "'s checksum does not match its text");
  EXPECT_FALSE(BrickCache::open(w.dir, w.key, "").cutWith) << "nothing is taken from a corrupt manifest";
  test::writeFile(manifest, text.substr(0, text.size() / 2));
  EXPECT_EQ(why(), "corrupt: " + manifest + " has no checksum line (truncated?)");
  fs::remove(manifest);
  EXPECT_EQ(why(), "incomplete: no manifest.json");
  test::writeFile(manifest, text);
  EXPECT_EQ(why(), "");
}

TEST(BrickCache, ARankChecksOnlyTheBricksItReads) {
  const Written w = writeTurnedGrid(test::scratchDirFor("bricks"));
  const std::size_t last = w.partition.bricks.size() - 1;
  flipByte(w.dir + "/bricks.bin", std::size_t(fs::file_size(w.dir + "/bricks.bin")) - 100);  // in the last brick
  EXPECT_FALSE(BrickCache::open(w.dir, w.key, "").cache) << "checked whole, it is corrupt";
  const auto opened = BrickCache::open(w.dir, w.key, "", 0, false);
  ASSERT_TRUE(opened.cache) << opened.whyNot;
  std::vector<std::size_t> others;
  for (std::size_t b = 0; b < last; ++b) others.push_back(b);
  EXPECT_EQ(opened.cache->checkBricks(others), "");
  EXPECT_NE(opened.cache->checkBricks({0, last}).find("corrupt: brick " + std::to_string(last)), std::string::npos);
  EXPECT_NE(opened.cache->checkBricks({last + 5}).find("corrupt: no brick"), std::string::npos);
}

TEST(BrickCache, ANonFiniteRangeAndATrailingSlash) {
  const fs::path scratch = test::scratchDirFor("bricks");
  auto m = std::make_shared<TetMesh>(test::turnedGrid(5));
  m->arrays[0].values[3] = std::numeric_limits<float>::quiet_NaN();  // a fill value
  m->arrays.push_back({"inf", std::vector<float>(m->vertexCount(), std::numeric_limits<float>::infinity()), 0});
  const BrickPartition p = partitionMesh(m, makeBudget({300, std::nullopt}));
  const MeshSummary s = summarize(*m);
  writeBrickCache(p, s, keyFor(300), (scratch / "c").string() + "/");
  const auto opened = BrickCache::open((scratch / "c").string(), keyFor(300), "");
  ASSERT_TRUE(opened.cache) << opened.whyNot;
  EXPECT_EQ(std::isnan(opened.cache->summary().ranges[0].lo), std::isnan(s.ranges[0].lo));
  EXPECT_EQ(opened.cache->summary().ranges[1].hi, std::numeric_limits<float>::infinity());
}

TEST(BrickCache, ACacheWrittenForOneArrayServesOnlyThatName) {
  const fs::path scratch = test::scratchDirFor("bricks");
  auto m = std::make_shared<const TetMesh>(test::turnedGrid(5));
  CacheKey k = keyFor(300);
  k.array = m->arrays[0].name;
  writeBrickCache(partitionMesh(m, makeBudget({300, std::nullopt})), summarize(*m), k, (scratch / "c").string());
  EXPECT_TRUE(BrickCache::open((scratch / "c").string(), k, m->arrays[0].name).cache);
  CacheKey plain = k;
  plain.array = "";
  EXPECT_EQ(BrickCache::open((scratch / "c").string(), plain, "").whyNot,
            "stale: it was written for --array " + m->arrays[0].name + ", and no --array asks for the file's first");
}

TEST(BrickCache, AnotherVersionIsStale) {
  const Written w = writeTurnedGrid(test::scratchDirFor("bricks"));
  const std::string manifest = w.dir + "/manifest.json";
  std::string text;
  {
    std::ifstream in(manifest, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  // Rewritten as a version-0 cache would be, its checksum made anew.
  std::string body = text.substr(0, text.rfind("\n#xxh3 "));
  const std::string field = "\"version\": " + std::to_string(kCacheVersion);
  ASSERT_NE(body.find(field), std::string::npos);
  body.replace(body.find(field), field.size(), "\"version\": 0");
  // With the checksum the writer would give it (XXH3-64 of the text), so only the
  // version differs.
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(XXH3_64bits(body.data(), body.size())));
  test::writeFile(manifest, body + "\n#xxh3 " + hex + "\n");
  EXPECT_EQ(BrickCache::open(w.dir, w.key, "").whyNot,
            "stale: format version 0, this ptvr writes version " + std::to_string(kCacheVersion));
}

TEST(BrickCache, ARewriteReplacesTheOldCacheWhole) {
  const fs::path scratch = test::scratchDirFor("bricks");
  Written w = writeTurnedGrid(scratch, 300);
  const Written again = writeTurnedGrid(scratch, 200);
  EXPECT_FALSE(BrickCache::open(w.dir, w.key, "").cache);
  const auto opened = BrickCache::open(again.dir, again.key, "");
  ASSERT_TRUE(opened.cache) << opened.whyNot;
  EXPECT_EQ(opened.partition->bricks.size(), again.partition.bricks.size());
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(scratch)) entries += e.path().filename() == "cache" ? 1 : 100;
  EXPECT_EQ(entries, 1u) << "an old or partial cache is left beside the new one";
}

TEST(BrickCache, AFailedWriteLeavesNothingUnderItsName) {
  const fs::path scratch = test::scratchDirFor("bricks");
  auto m = std::make_shared<const TetMesh>(test::turnedGrid(8));
  const BrickPartition p = partitionMesh(m, makeBudget({400, std::nullopt}));
  const std::string dir = (scratch / "cache").string();
  // A limit on file size fails the write as a full disk does (EFBIG instead of ENOSPC);
  // SIGXFSZ ignored, as it must be for write() to return the error.
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 20000;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string error;
  try {
    writeBrickCache(p, summarize(*m), keyFor(400), dir);
  } catch (const Error& e) {
    error = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, oldHandler);
  EXPECT_NE(error.find("brick cache: cannot write " + dir + ".partial-"), std::string::npos) << error;
  EXPECT_NE(error.find("File too large"), std::string::npos) << error;
  EXPECT_TRUE(fs::is_empty(scratch)) << "a failed write left files behind";
  EXPECT_EQ(BrickCache::open(dir, keyFor(400), "").whyNot, "absent");
}

TEST(BrickCache, ABrickChangedAfterOpeningIsNotRendered) {
  const Written w = writeTurnedGrid(test::scratchDirFor("bricks"));
  const auto opened = BrickCache::open(w.dir, w.key, "");
  ASSERT_TRUE(opened.cache);
  flipByte(w.dir + "/bricks.bin", 10);
  try {
    opened.partition->mesh(0);
    FAIL() << "a changed brick was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("brick 0 in " + w.dir + "/bricks.bin no longer matches its checksum"),
              std::string::npos)
        << e.what();
  }
}

// A store whose loads take a while and are counted.
class SlowStore : public BrickStore {
public:
  std::shared_ptr<const TetMesh> load(std::size_t b) const override {
    const int now = ++inFlight;
    maxInFlight = std::max(maxInFlight.load(), now);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    {
      std::lock_guard lock(mutex);
      loads.push_back(b);
    }
    ++loadCount;
    --inFlight;
    if (b == failing) throw Error("SlowStore: brick " + std::to_string(b) + " cannot be read");
    auto m = std::make_shared<TetMesh>();
    m->sourcePath = "brick" + std::to_string(b);
    return m;
  }
  std::size_t bytes(std::size_t) const override { return 1; }
  mutable std::mutex mutex;
  mutable std::vector<std::size_t> loads;  // in the order read
  mutable std::atomic<int> inFlight{0}, maxInFlight{0}, loadCount{0};
  std::size_t failing = 1000;
};

BrickPartition partitionOn(std::shared_ptr<SlowStore> store, std::size_t n) {
  BrickPartition p;
  p.bricks.resize(n);
  p.store = std::move(store);
  return p;
}

TEST(BrickPrefetch, ReadsInOrderAndPassesOverWhatIsSkipped) {
  auto store = std::make_shared<SlowStore>();
  const BrickPartition p = partitionOn(store, 8);
  {
    BrickPrefetch prefetch(p, {7, 6, 5, 4, 3, 2}, 1);
    EXPECT_EQ(prefetch.take(0)->sourcePath, "brick7");
    EXPECT_EQ(prefetch.take(1)->sourcePath, "brick6");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // 5 is read ahead meanwhile
    EXPECT_EQ(prefetch.take(4)->sourcePath, "brick3");           // 5 and 4 passed over
    EXPECT_THROW(prefetch.take(3), Error);
  }  // 2 was perhaps read ahead; the destructor stops the reader
  ASSERT_GE(store->loads.size(), 4u);
  EXPECT_EQ(store->loads[0], 7u);
  EXPECT_EQ(store->loads[1], 6u);
  EXPECT_EQ(store->loads[2], 5u) << "one brick ahead";
  EXPECT_LE(store->loads.size(), 5u);
  EXPECT_EQ(store->maxInFlight, 1) << "one reader thread";
}

TEST(BrickPrefetch, HoldsAtMostAheadUntakenBricks) {
  auto store = std::make_shared<SlowStore>();
  const BrickPartition p = partitionOn(store, 6);
  BrickPrefetch prefetch(p, {0, 1, 2, 3, 4, 5}, 2);
  std::this_thread::sleep_for(std::chrono::milliseconds(60));
  EXPECT_EQ(store->loadCount, 2) << "read ahead of the drawing, up to `ahead`";
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(prefetch.take(i)->sourcePath, "brick" + std::to_string(i));
}

TEST(BrickPrefetch, HandsOnALoadsError) {
  auto store = std::make_shared<SlowStore>();
  store->failing = 2;
  const BrickPartition p = partitionOn(store, 4);
  BrickPrefetch prefetch(p, {0, 1, 2, 3});
  prefetch.take(0);
  prefetch.take(1);
  try {
    prefetch.take(2);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "SlowStore: brick 2 cannot be read");
  }
  EXPECT_EQ(prefetch.take(3)->sourcePath, "brick3");
}

}  // namespace
}  // namespace ptvr::bricks
