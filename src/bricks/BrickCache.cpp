// Opening and reading the brick cache (bricks/BrickCache.h, docs/brick-cache.md, "When a
// cache is used").
#include "bricks/BrickCache.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <omp.h>
#include <xxhash.h>

#include "bricks/BrickCacheFormat.h"
#include "core/Clock.h"
#include "core/Error.h"

namespace ptvr::bricks {

namespace fs = std::filesystem;
using namespace format;

namespace {

void readAll(int fd, const std::string& path, void* data, std::size_t bytes, std::size_t offset) {
  char* p = static_cast<char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::pread(fd, p, std::min<std::size_t>(bytes, std::size_t(1) << 30), off_t(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error("brick cache: cannot read " + path + ": " + errnoText(errno));
    if (n == 0) throw Error("brick cache: " + path + " ends early (truncated since it was opened)");
    p += n;
    bytes -= std::size_t(n);
    offset += std::size_t(n);
  }
}

// What makes a key differ, for whyNot: the first field that does.
std::string keyDifference(const CacheKey& cache, const CacheKey& asked) {
  if (cache.source.path != asked.source.path)
    return "it was made from " + cache.source.path + ", not " + asked.source.path;
  if (cache.source.size != asked.source.size || cache.source.mtimeNs != asked.source.mtimeNs)
    return cache.source.path + " changed since the cache was made (size or modification time)";
  if (!(cache.q == asked.q)) return "the q file differs from the one it was made with";
  if (cache.format != asked.format) return "it was read with --format '" + cache.format + "'";
  if (cache.timeStep != asked.timeStep) return "it holds time step " + std::to_string(cache.timeStep);
  if (cache.sanitize != asked.sanitize) return "it was read with --sanitize " + std::string(cache.sanitize ? "on" : "off");
  const auto budget = [](const BudgetOptions& b) {
    if (b.brickCells) return "--brick-cells " + std::to_string(*b.brickCells);
    if (b.gpuMemory) return "--gpu-memory " + *b.gpuMemory;
    return std::string("no budget");
  };
  return "it was cut with " + budget(cache.budget) + ", not " + budget(asked.budget);
}

// Two budgets ask for the same bricks: the same cell count, or the same bytes however
// they are written ("256M", "256MiB").
bool sameBudget(const BudgetOptions& a, const BudgetOptions& b) {
  if (a.brickCells != b.brickCells || a.gpuMemory.has_value() != b.gpuMemory.has_value()) return false;
  return !a.gpuMemory || parseByteSize("--gpu-memory", *a.gpuMemory) == parseByteSize("--gpu-memory", *b.gpuMemory);
}

}  // namespace

BrickCache::~BrickCache() {
  if (fd_ >= 0) ::close(fd_);
}

// The manifest's JSON text, or why there is none to trust ("" when there is).
std::string BrickCache::readManifest(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "incomplete: no " + std::string(kManifest);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string manifest = buffer.str();
  const std::size_t mark = manifest.rfind(std::string("\n") + kChecksumPrefix);
  if (mark == std::string::npos) return "corrupt: " + path + " has no checksum line (truncated?)";
  text = manifest.substr(0, mark);
  std::string given = manifest.substr(mark + 1 + std::strlen(kChecksumPrefix));
  while (!given.empty() && (given.back() == '\n' || given.back() == '\r')) given.pop_back();
  if (given != hex(XXH3_64bits(text.data(), text.size()))) return "corrupt: " + path + "'s checksum does not match its text";
  return "";
}

std::string BrickCache::takeManifest(const std::string& text, const CacheKey& key, const std::string& array,
                                     BrickPartition& partition) {
  const json body = json::parse(text);
  if (body.at("format").get<std::string>() != kFormatName) return "corrupt: not a ptvr brick cache";
  const int version = body.at("version").get<int>();
  if (version != kCacheVersion)
    return "stale: format version " + std::to_string(version) + ", this ptvr writes version " +
           std::to_string(kCacheVersion);
  key_ = keyFrom(body.at("key"));
  keyRead_ = true;
  CacheKey asked = key;
  if (!key.budget.given()) asked.budget = key_.budget;  // no budget given: the cache's
  CacheKey had = key_;
  if (sameBudget(had.budget, asked.budget)) had.budget = asked.budget;
  had.array = asked.array;  // the array is checked below, against what the cache holds
  if (!(had == asked)) return "stale: " + keyDifference(key_, asked);
  if (array.empty() && !key_.array.empty())
    return "stale: it was written for --array " + key_.array + ", and no --array asks for the file's first";

  const json& s = body.at("summary");
  summary_.sourcePath = s.at("source_path").get<std::string>();
  summary_.bounds.lo = vec3From(s.at("lo"));
  summary_.bounds.hi = vec3From(s.at("hi"));
  summary_.cells = s.at("cells");
  summary_.vertices = s.at("vertices");
  for (const json& a : s.at("arrays")) {
    summary_.arrays.push_back(a.at("name").get<std::string>());
    summary_.ranges.push_back({float(numberFrom(a.at("lo"))), float(numberFrom(a.at("hi")))});
  }
  if (!array.empty() && std::find(summary_.arrays.begin(), summary_.arrays.end(), array) == summary_.arrays.end()) {
    std::string names;
    for (const auto& n : summary_.arrays) names += (names.empty() ? "" : ", ") + n;
    return "stale: it holds the point arrays " + (names.empty() ? "(none)" : names) + ", not '" + array + "'";
  }

  const json& pj = body.at("partition");
  partition.origin = origin_ = vec3From(pj.at("origin"));
  partition.stats = statsFrom(pj.at("stats"));
  for (const json& n : pj.at("nodes")) {
    KdNode node;
    node.axis = n.at(0);
    node.split = n.at(1);
    node.child[0] = n.at(2);
    node.child[1] = n.at(3);
    node.brick = n.at(4);
    partition.nodes.push_back(node);
  }
  for (const json& b : body.at("bricks")) {
    Brick brick;
    brick.lo = vec3From(b.at("lo"));
    brick.hi = vec3From(b.at("hi"));
    brick.cells = b.at("cells");
    brick.vertices = b.at("vertices");
    Entry e;
    e.cells = brick.cells;
    e.vertices = brick.vertices;
    e.offset = b.at("offset");
    e.bytes = b.at("bytes");
    e.nonManifoldFaces = b.at("non_manifold_faces");
    e.checksum = std::stoull(b.at("xxh3").get<std::string>(), nullptr, 16);
    if (e.bytes != brickBytes(brick.cells, brick.vertices, summary_.arrays.size()))
      return "corrupt: brick " + std::to_string(partition.bricks.size()) + "'s size does not match its counts";
    partition.bricks.push_back(brick);
    entries_.push_back(e);
  }
  // The tree, walked from its root, reaches every node once, splits on an axis, and names
  // every brick once (a tree that does not would hang or overrun backToFront).
  if (partition.nodes.empty()) return "corrupt: the k-d tree has no root";
  std::vector<int> named(partition.bricks.size(), 0);
  std::vector<char> seen(partition.nodes.size(), 0);
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const int at = stack.back();
    stack.pop_back();
    if (at < 0 || std::size_t(at) >= partition.nodes.size() || seen[std::size_t(at)])
      return "corrupt: the k-d tree is not a tree (node " + std::to_string(at) + ")";
    seen[std::size_t(at)] = 1;
    const KdNode& n = partition.nodes[std::size_t(at)];
    if (n.leaf()) {
      if (std::size_t(n.brick) >= named.size()) return "corrupt: the k-d tree names brick " + std::to_string(n.brick);
      ++named[std::size_t(n.brick)];
      continue;
    }
    if (n.axis < 0 || n.axis > 2) return "corrupt: a k-d node splits on axis " + std::to_string(n.axis);
    stack.push_back(n.child[0]);
    stack.push_back(n.child[1]);
  }
  if (std::count(seen.begin(), seen.end(), 1) != std::ptrdiff_t(seen.size()) ||
      std::count(named.begin(), named.end(), 1) != std::ptrdiff_t(named.size()))
    return "corrupt: the k-d tree does not name each brick once";
  dataBytes_ = body.at("data").at("bytes");
  return "";
}

std::string BrickCache::checkData() {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(dataPath_, ec);
  if (ec) return "incomplete: no " + dataPath_;
  if (size != dataBytes_)
    return "truncated: " + dataPath_ + " has " + std::to_string(size) + " bytes, the manifest says " +
           std::to_string(dataBytes_);
  for (const Entry& e : entries_)
    if (e.offset > size || e.bytes > size - e.offset) return "corrupt: a brick lies past the end of " + dataPath_;
  fd_ = ::open(dataPath_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) return "unreadable: " + dataPath_ + ": " + errnoText(errno);
  return "";
}

std::string BrickCache::checkBricks(const std::vector<std::size_t>& bricks, int threads) const {
  // Read in chunks (never mapped: mapped pages would count in the process's resident
  // memory), bricks in parallel.
  std::vector<std::string> bad(bricks.size());
  const int n = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel num_threads(n)
  {
    std::vector<char> chunk;
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t i = 0; i < std::int64_t(bricks.size()); ++i) {
      const std::size_t b = bricks[std::size_t(i)];
      if (b >= entries_.size()) {
        bad[std::size_t(i)] = "corrupt: no brick " + std::to_string(b);
        continue;
      }
      const Entry& e = entries_[b];
      XXH3_state_t* state = XXH3_createState();
      XXH3_64bits_reset(state);
      try {
        if (chunk.empty()) chunk.resize(std::size_t(8) << 20);
        for (std::size_t at = 0; at < e.bytes; at += chunk.size()) {
          const std::size_t len = std::min(chunk.size(), e.bytes - at);
          readAll(fd_, dataPath_, chunk.data(), len, e.offset + at);
          XXH3_64bits_update(state, chunk.data(), len);
        }
        if (XXH3_64bits_digest(state) != e.checksum)
          bad[std::size_t(i)] = "corrupt: brick " + std::to_string(b) + " in " + dataPath_ + " does not match its checksum";
      } catch (const std::exception& err) {
        bad[std::size_t(i)] = std::string("unreadable: ") + err.what();
      }
      XXH3_freeState(state);
    }
  }
  for (const std::string& why : bad)
    if (!why.empty()) return why;
  return "";
}

BrickCache::Opened BrickCache::open(const std::string& dirName, const CacheKey& key, const std::string& array,
                                    int threads, bool checkAll) {
  const auto t0 = Clock::now();
  Opened out;
  std::shared_ptr<BrickCache> cache;
  const auto done = [&](std::string whyNot) {
    out.whyNot = std::move(whyNot);
    if (!out.whyNot.empty() && cache && cache->keyRead_) out.cutWith = cache->key_.budget;
    out.seconds = secondsSince(t0);
    return out;
  };
  std::error_code ec;
  if (!fs::is_directory(dirName, ec)) return done("absent");
  const std::string manifestPath = dirName + "/" + kManifest;
  std::string text;
  if (std::string why = readManifest(manifestPath, text); !why.empty()) return done(why);
  cache = std::shared_ptr<BrickCache>(new BrickCache());
  auto partition = std::make_shared<BrickPartition>();
  try {
    if (std::string why = cache->takeManifest(text, key, array, *partition); !why.empty()) return done(why);
  } catch (const std::exception& e) {  // JSON that does not parse, or a field missing or of the wrong type
    return done("corrupt: " + manifestPath + ": " + e.what());
  }
  cache->dir_ = dirName;
  cache->dataPath_ = dirName + "/" + kData;
  if (std::string why = cache->checkData(); !why.empty()) return done(why);
  if (checkAll) {
    std::vector<std::size_t> all(cache->entries_.size());
    for (std::size_t b = 0; b < all.size(); ++b) all[b] = b;
    if (std::string why = cache->checkBricks(all, threads); !why.empty()) return done(why);
  }
  partition->store = cache;
  out.cache = cache;
  out.partition = partition;
  return done("");
}

std::shared_ptr<const TetMesh> BrickCache::load(std::size_t b) const {
  if (b >= entries_.size()) throw Error("brick cache: " + dir_ + " has no brick " + std::to_string(b));
  const Entry& e = entries_[b];
  auto mesh = std::make_shared<TetMesh>();
  mesh->sourcePath = summary_.sourcePath + "#brick" + std::to_string(b);
  mesh->origin = origin_;
  mesh->positions.resize(e.vertices);
  mesh->tets.resize(e.cells);
  std::vector<std::array<std::int32_t, 4>> neighbors(e.cells);
  for (const std::string& name : summary_.arrays) mesh->arrays.push_back({name, std::vector<float>(e.vertices), 0});
  std::size_t at = e.offset;
  XXH3_state_t* state = XXH3_createState();
  XXH3_64bits_reset(state);
  try {
    for (const Section& s : sectionsOf(*mesh, neighbors)) {
      readAll(fd_, dataPath_, const_cast<void*>(s.data), s.bytes, at);
      XXH3_64bits_update(state, s.data, s.bytes);
      at += s.bytes;
    }
  } catch (...) {
    XXH3_freeState(state);
    throw;
  }
  const std::uint64_t sum = XXH3_64bits_digest(state);
  XXH3_freeState(state);
  if (sum != e.checksum)
    throw Error("brick cache: brick " + std::to_string(b) + " in " + dataPath_ +
                " no longer matches its checksum (the file changed while it was open)");
  mesh->adoptAdjacency(std::move(neighbors), e.nonManifoldFaces);
  return mesh;
}

}  // namespace ptvr::bricks
