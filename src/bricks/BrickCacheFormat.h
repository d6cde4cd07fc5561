#pragma once
// The brick cache's layout (docs/brick-cache.md), shared by its writer
// (BrickCacheWrite.cpp) and its reader (BrickCache.cpp): the file names, a brick's
// sections in bricks.bin, and the manifest's JSON for what both sides read and write.
// Internal to ptvr_bricks.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bricks/BrickCache.h"

namespace ptvr::bricks::format {

static_assert(std::endian::native == std::endian::little, "the brick cache is little-endian, as written");

using nlohmann::json;

inline constexpr const char* kFormatName = "ptvr brick cache";
inline constexpr const char* kManifest = "manifest.json";
inline constexpr const char* kData = "bricks.bin";
inline constexpr const char* kChecksumPrefix = "#xxh3 ";  // the manifest's last line
inline constexpr std::size_t kAlign = 64;                 // bricks' offsets in bricks.bin

// 16 lower-case hex digits.
std::string hex(std::uint64_t v);
inline std::size_t alignUp(std::size_t n) { return (n + kAlign - 1) / kAlign * kAlign; }

// A brick's sections in bricks.bin, in order: positions, cells, adjacency, each array.
struct Section {
  const void* data;
  std::size_t bytes;
};
std::vector<Section> sectionsOf(const TetMesh& m, const std::vector<std::array<std::int32_t, 4>>& neighbors);
std::size_t brickBytes(std::size_t cells, std::size_t vertices, std::size_t arrays);

// The manifest text: `body` and its checksum line.
std::string manifestText(const json& body);

std::string errnoText(int e);

json keyJson(const CacheKey& k);
CacheKey keyFrom(const json& j);
// A number as JSON, non-finite ones as the strings "nan", "inf", "-inf" (JSON has no
// such numbers; a NaN in an array's range must not make the cache unreadable).
json number(double v);
double numberFrom(const json& j);
json vec3(const glm::dvec3& v);
glm::dvec3 vec3From(const json& j);
json statsJson(const PartitionStats& s);
PartitionStats statsFrom(const json& j);

}  // namespace ptvr::bricks::format
