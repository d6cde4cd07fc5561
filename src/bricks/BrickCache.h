#pragma once
// The brick cache (issue #18, "beyond host memory"): a mesh's bricks written once to a
// directory, by `ptvr convert --bricks DIR` or by `ptvr render --brick-cache DIR` on first
// use, then read back one brick at a time, so that a frame holds only the bricks it is
// drawing and never the mesh. The format is docs/brick-cache.md (version kCacheVersion):
//
//   DIR/manifest.json  what the cache was made from (the source file's path, size and
//                      time, the reader options, the budget), the mesh's summary, the k-d
//                      tree, and each brick's box, counts, offset and XXH3-64 checksum;
//                      its last line is the XXH3-64 of the text before it.
//   DIR/bricks.bin     each brick's positions, cells, face adjacency and point arrays,
//                      raw little-endian, at 64-byte aligned offsets.
//
// Written atomically: into DIR.partial-<host>-<pid>, every file synced, then renamed onto DIR;
// a failed write (a full disk included) removes it, so a half-written cache is never
// under DIR's name. Opened only when the manifest's checksum, version and key match and
// bricks.bin has the size and every brick the checksum the manifest gives; load()
// checks the brick's checksum again as it reads it.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bricks/BrickBudget.h"
#include "bricks/BrickPartition.h"
#include "core/MeshSummary.h"
#include "io/FileIdentity.h"

namespace ptvr::bricks {

// Bump when the layout or the meaning of a field changes: an older cache is then stale.
inline constexpr int kCacheVersion = 1;

// What a cache is made from: a cache whose key differs is stale.
struct CacheKey {
  io::FileIdentity source, q;  // the mesh file, and PLOT3D's q file when there is one
  std::string format;          // --format as given ("" : by the file's extension)
  int timeStep = 0;
  bool sanitize = false;
  BudgetOptions budget;        // as given
  // --array as given when it was written: "" means the bricks hold the file's first array
  // first (or every array); a cache written for one named array serves only that name.
  std::string array;
  bool operator==(const CacheKey&) const = default;
};

struct CacheWriteOptions {
  bool progress = false;  // a progress line on stderr
  int threads = 0;        // 0: OpenMP's default
};

// Writes `partition` (its bricks held in memory) of the mesh `summary` describes as the
// cache DIR, replacing what DIR held. Throws Error naming the file and the cause (a full
// disk: the write's error) after removing what it wrote. Returns the bytes written.
std::size_t writeBrickCache(const BrickPartition& partition, const MeshSummary& summary, const CacheKey& key,
                            const std::string& dir, const CacheWriteOptions& options = {});

class BrickCache : public BrickStore {
public:
  struct Opened {
    std::shared_ptr<const BrickCache> cache;  // null: not usable, see whyNot
    // The bricks (their meshes null: the cache loads them), the k-d tree and the stats;
    // its store is `cache`.
    std::shared_ptr<const BrickPartition> partition;
    std::string whyNot;  // "absent", "stale: ...", "corrupt: ...", "truncated: ..."
    // The budget the cache was cut with, when its manifest could be read (a stale or a
    // truncated cache): what to cut it with again when no budget is given.
    std::optional<BudgetOptions> cutWith;
    double seconds = 0;  // reading the manifest and checking the bricks
  };
  // Opens DIR when it is a complete cache of `key` holding the point array `array` (empty:
  // any; the first is then mapped). Never throws for what is wrong with the cache: that
  // is whyNot.
  // `checkBricks` false: the bricks' checksums are left to checkBricks() (an MPI rank
  // checks only the bricks it reads); sizes and the manifest are checked either way.
  static Opened open(const std::string& dir, const CacheKey& key, const std::string& array, int threads = 0,
                     bool checkBricks = true);
  // Why some of `bricks` do not match their checksums ("corrupt: brick N ..."), or "".
  std::string checkBricks(const std::vector<std::size_t>& bricks, int threads = 0) const;

  const std::string& dir() const { return dir_; }
  const MeshSummary& summary() const { return summary_; }
  const BudgetOptions& budget() const { return key_.budget; }
  std::size_t dataBytes() const { return dataBytes_; }

  std::shared_ptr<const TetMesh> load(std::size_t brick) const override;
  std::size_t bytes(std::size_t brick) const override { return entries_.at(brick).bytes; }

  // The layout of one brick in bricks.bin (public for the writer and the tests).
  struct Entry {
    std::size_t cells = 0, vertices = 0;
    std::size_t offset = 0, bytes = 0;
    std::size_t nonManifoldFaces = 0;
    std::uint64_t checksum = 0;
  };

  ~BrickCache() override;

private:
  BrickCache() = default;
  // The steps of open(); each returns why the cache is not usable, or "".
  static std::string readManifest(const std::string& path, std::string& text);
  std::string takeManifest(const std::string& text, const CacheKey& key, const std::string& array,
                           BrickPartition& partition);
  std::string checkData();
  std::string dir_, dataPath_;
  CacheKey key_;
  bool keyRead_ = false;
  MeshSummary summary_;
  std::vector<Entry> entries_;
  glm::dvec3 origin_{0.0};
  std::size_t dataBytes_ = 0;
  int fd_ = -1;
};

}  // namespace ptvr::bricks
