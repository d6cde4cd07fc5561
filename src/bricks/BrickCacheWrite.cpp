// Writing the brick cache (bricks/BrickCache.h, docs/brick-cache.md, "Writing").
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <filesystem>

#include <omp.h>
#include <xxhash.h>

#include "bricks/BrickCache.h"
#include "bricks/BrickCacheFormat.h"
#include "core/Error.h"
#include "core/ProgressMeter.h"

namespace ptvr::bricks {

namespace fs = std::filesystem;
using namespace format;

namespace {

// Writes all of `bytes` at `offset`; throws naming `path` with the system's reason (a full
// disk is ENOSPC, a file-size limit EFBIG).
void writeAll(int fd, const std::string& path, const void* data, std::size_t bytes, std::size_t offset) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::pwrite(fd, p, std::min<std::size_t>(bytes, std::size_t(1) << 30), off_t(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error("brick cache: cannot write " + path + ": " + errnoText(n < 0 ? errno : ENOSPC));
    p += n;
    bytes -= std::size_t(n);
    offset += std::size_t(n);
  }
}

void syncFile(int fd, const std::string& path) {
  if (::fsync(fd) != 0) throw Error("brick cache: cannot sync " + path + ": " + errnoText(errno));
}

void syncDirectory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// This writer's tag in the names of its folders beside DIR: "<host>-<pid>", so that writers
// on the hosts of a shared file system never take each other's folders.
std::string writerTag() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  return std::string(host) + "-" + std::to_string(::getpid());
}

// Removes what writers on this host that died left: DIR.partial-<host>-<pid> and
// DIR.old-<host>-<pid> of processes no longer running.
void removeDeadWriters(const fs::path& dir) {
  std::error_code ec;
  const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
  const std::string tag = writerTag();
  const std::string host = tag.substr(0, tag.rfind('-') + 1);
  for (const char* kind : {".partial-", ".old-"}) {
    const std::string prefix = dir.filename().string() + kind + host;
    for (const auto& e : fs::directory_iterator(parent, ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind(prefix, 0) != 0) continue;
      char* end = nullptr;
      const long pid = std::strtol(name.c_str() + prefix.size(), &end, 10);
      if (pid > 0 && *end == '\0' && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH) fs::remove_all(e.path(), ec);
    }
  }
}

// Each brick's place in bricks.bin (an aligned offset) and size; returns the file's size.
std::size_t layOut(const BrickPartition& p, std::size_t arrays, std::vector<BrickCache::Entry>& entries) {
  entries.assign(p.bricks.size(), {});
  std::size_t total = 0;
  for (std::size_t b = 0; b < p.bricks.size(); ++b) {
    if (!p.bricks[b].mesh) throw Error("brick cache: brick " + std::to_string(b) + " is not in memory");
    if (p.bricks[b].mesh->arrays.size() != arrays)
      throw Error("brick cache: brick " + std::to_string(b) + " has " + std::to_string(p.bricks[b].mesh->arrays.size()) +
                  " arrays, the mesh " + std::to_string(arrays));
    entries[b].cells = p.bricks[b].cells;
    entries[b].vertices = p.bricks[b].vertices;
    entries[b].offset = total;
    entries[b].bytes = brickBytes(p.bricks[b].cells, p.bricks[b].vertices, arrays);
    total = alignUp(total + entries[b].bytes);
  }
  return total;
}

// Writes bricks.bin at `path`, the bricks in parallel, and fills each entry's checksum.
void writeData(const BrickPartition& p, std::vector<BrickCache::Entry>& entries, std::size_t total,
               const std::string& path, const CacheWriteOptions& options) {
  const int fd = ::open(path.c_str(), O_CREAT | O_TRUNC | O_WRONLY | O_CLOEXEC, 0644);
  if (fd < 0) throw Error("brick cache: cannot create " + path + ": " + errnoText(errno));
  ProgressMeter progress(options.progress, "brick cache", total, "");
  std::string failure;
  std::atomic<bool> failed{false};
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::int64_t i = 0; i < std::int64_t(p.bricks.size()); ++i) {
    if (failed) continue;
    const std::size_t b = std::size_t(i);
    try {
      const TetMesh& m = *p.bricks[b].mesh;
      // The adjacency goes into the cache so a brick read back needs not build it.
      const auto& neighbors = m.neighbors();
      XXH3_state_t* state = XXH3_createState();
      XXH3_64bits_reset(state);
      std::size_t at = entries[b].offset;
      try {
        for (const Section& s : sectionsOf(m, neighbors)) {
          writeAll(fd, path, s.data, s.bytes, at);
          XXH3_64bits_update(state, s.data, s.bytes);
          at += s.bytes;
        }
      } catch (...) {
        XXH3_freeState(state);
        throw;
      }
      entries[b].checksum = XXH3_64bits_digest(state);
      XXH3_freeState(state);
      entries[b].nonManifoldFaces = m.nonManifoldFaces();
      progress.advance(entries[b].bytes);
    } catch (const std::exception& e) {  // Error, or bad_alloc: nothing may leave the loop
#pragma omp critical(ptvr_brick_cache_write)
      if (!failed.exchange(true)) failure = "brick cache: brick " + std::to_string(b) + ": " + e.what();
    }
  }
  // The file's full size, so that a reader can tell it complete (the last brick's
  // alignment padding included).
  if (!failed && ::ftruncate(fd, off_t(total)) != 0) {
    failed = true;
    failure = "brick cache: cannot size " + path + ": " + errnoText(errno);
  }
  if (!failed && ::fsync(fd) != 0) {
    failed = true;
    failure = "brick cache: cannot sync " + path + ": " + errnoText(errno);
  }
  ::close(fd);
  if (failed) throw Error(failure);
  progress.advance(total);
}

json manifestBody(const BrickPartition& p, const MeshSummary& summary, const CacheKey& key,
                  const std::vector<BrickCache::Entry>& entries, std::size_t total) {
  json body;
  body["format"] = kFormatName;
  body["version"] = kCacheVersion;
  body["key"] = keyJson(key);
  json arrays = json::array();
  for (std::size_t a = 0; a < summary.arrays.size(); ++a)
    arrays.push_back({{"name", summary.arrays[a]}, {"lo", number(summary.ranges[a].lo)}, {"hi", number(summary.ranges[a].hi)}});
  body["summary"] = {{"source_path", summary.sourcePath}, {"lo", vec3(summary.bounds.lo)},
                     {"hi", vec3(summary.bounds.hi)},     {"cells", summary.cells},
                     {"vertices", summary.vertices},      {"arrays", arrays}};
  json nodes = json::array();
  for (const KdNode& n : p.nodes) nodes.push_back({n.axis, n.split, n.child[0], n.child[1], n.brick});
  body["partition"] = {{"origin", vec3(p.origin)}, {"stats", statsJson(p.stats)}, {"nodes", nodes}};
  json bricks = json::array();
  for (std::size_t b = 0; b < p.bricks.size(); ++b)
    bricks.push_back({{"lo", vec3(p.bricks[b].lo)},
                      {"hi", vec3(p.bricks[b].hi)},
                      {"cells", p.bricks[b].cells},
                      {"vertices", p.bricks[b].vertices},
                      {"non_manifold_faces", entries[b].nonManifoldFaces},
                      {"offset", entries[b].offset},
                      {"bytes", entries[b].bytes},
                      {"xxh3", hex(entries[b].checksum)}});
  body["data"] = {{"file", kData}, {"bytes", total}};
  body["bricks"] = bricks;
  return body;
}

// Checks that `dir` can be written: a folder's name, in a folder, not a file.
fs::path cacheFolder(const std::string& dirName) {
  std::string name = dirName;
  while (name.size() > 1 && name.back() == '/') name.pop_back();  // "DIR/" names DIR
  const fs::path dir = fs::path(name).lexically_normal();
  if (dir.filename().empty()) throw Error("brick cache: '" + dirName + "' names no directory");
  std::error_code ec;
  const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
  if (!fs::is_directory(parent, ec))
    throw Error("brick cache: cannot write " + dirName + ": " + parent.string() + " is not a directory");
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw Error("brick cache: " + dirName + " exists and is not a directory");
  return dir;
}

}  // namespace

std::size_t writeBrickCache(const BrickPartition& p, const MeshSummary& summary, const CacheKey& key,
                            const std::string& dirName, const CacheWriteOptions& options) {
  const fs::path dir = cacheFolder(dirName);
  removeDeadWriters(dir);
  const std::string tag = writerTag();
  const std::string tmp = dir.string() + ".partial-" + tag;
  std::error_code ec;
  fs::remove_all(tmp, ec);
  if (!fs::create_directory(tmp, ec))
    throw Error("brick cache: cannot make " + tmp + ": " + (ec ? ec.message() : "it exists"));
  try {
    std::vector<BrickCache::Entry> entries;
    const std::size_t total = layOut(p, summary.arrays.size(), entries);
    writeData(p, entries, total, tmp + "/" + kData, options);
    const std::string manifest = manifestText(manifestBody(p, summary, key, entries, total));
    const std::string manifestPath = tmp + "/" + kManifest;
    const int fd = ::open(manifestPath.c_str(), O_CREAT | O_TRUNC | O_WRONLY | O_CLOEXEC, 0644);
    if (fd < 0) throw Error("brick cache: cannot create " + manifestPath + ": " + errnoText(errno));
    try {
      writeAll(fd, manifestPath, manifest.data(), manifest.size(), 0);
      syncFile(fd, manifestPath);
    } catch (...) {
      ::close(fd);
      throw;
    }
    ::close(fd);
    syncDirectory(tmp);

    // Into place: an old cache (stale) moves aside first, then goes; when the new one
    // cannot take its place, the old one goes back.
    const std::string old = dir.string() + ".old-" + tag;
    fs::remove_all(old, ec);
    bool movedOld = false;
    if (fs::exists(dir, ec)) {
      fs::rename(dir, old, ec);
      if (ec) throw Error("brick cache: cannot move the old " + dir.string() + " aside: " + ec.message());
      movedOld = true;
    }
    fs::rename(tmp, dir, ec);
    if (ec) {
      std::error_code ignored;
      if (movedOld) fs::rename(old, dir, ignored);
      throw Error("brick cache: cannot move " + tmp + " onto " + dir.string() + ": " + ec.message() +
                  " (another writer's cache may have taken its place)");
    }
    syncDirectory(dir.parent_path().empty() ? "." : dir.parent_path().string());
    fs::remove_all(old, ec);
    return total + manifest.size();
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(tmp, ignored);
    throw;
  }
}

}  // namespace ptvr::bricks
