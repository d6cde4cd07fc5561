#include "bricks/BrickCacheFormat.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <cstring>

#include <xxhash.h>

#include "core/Error.h"

namespace ptvr::bricks::format {

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::vector<Section> sectionsOf(const TetMesh& m, const std::vector<std::array<std::int32_t, 4>>& neighbors) {
  std::vector<Section> s{{m.positions.data(), m.positions.size() * sizeof(glm::vec3)},
                         {m.tets.data(), m.tets.size() * sizeof(Tet)},
                         {neighbors.data(), neighbors.size() * sizeof(neighbors[0])}};
  for (const PointArray& a : m.arrays) s.push_back({a.values.data(), a.values.size() * sizeof(float)});
  return s;
}

std::size_t brickBytes(std::size_t cells, std::size_t vertices, std::size_t arrays) {
  return vertices * sizeof(glm::vec3) + cells * (sizeof(Tet) + 4 * sizeof(std::int32_t)) + arrays * vertices * sizeof(float);
}

std::string errnoText(int e) { return std::strerror(e); }

std::string manifestText(const json& body) {
  const std::string text = body.dump(1);
  return text + "\n" + kChecksumPrefix + hex(XXH3_64bits(text.data(), text.size())) + "\n";
}

namespace {

json identity(const io::FileIdentity& f) { return {{"path", f.path}, {"size", f.size}, {"mtime_ns", f.mtimeNs}}; }

}  // namespace

json keyJson(const CacheKey& k) {
  json budget = json::object();
  budget["brick_cells"] = k.budget.brickCells ? json(*k.budget.brickCells) : json(nullptr);
  budget["gpu_memory"] = k.budget.gpuMemory ? json(*k.budget.gpuMemory) : json(nullptr);
  return {{"source", identity(k.source)}, {"q", identity(k.q)},       {"format", k.format},
          {"time_step", k.timeStep},     {"sanitize", k.sanitize},    {"budget", budget},
          {"array", k.array}};
}

CacheKey keyFrom(const json& j) {
  CacheKey k;
  const auto file = [](const json& f) {
    io::FileIdentity id;
    id.path = f.at("path").get<std::string>();
    id.size = f.at("size").get<std::uintmax_t>();
    id.mtimeNs = f.at("mtime_ns").get<std::int64_t>();
    return id;
  };
  k.source = file(j.at("source"));
  k.q = file(j.at("q"));
  k.format = j.at("format").get<std::string>();
  k.timeStep = j.at("time_step").get<int>();
  k.sanitize = j.at("sanitize").get<bool>();
  k.array = j.at("array").get<std::string>();
  const json& b = j.at("budget");
  if (!b.at("brick_cells").is_null()) k.budget.brickCells = b.at("brick_cells").get<std::size_t>();
  if (!b.at("gpu_memory").is_null()) k.budget.gpuMemory = b.at("gpu_memory").get<std::string>();
  return k;
}

json number(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

double numberFrom(const json& j) {
  if (!j.is_string()) return j.get<double>();
  const std::string s = j.get<std::string>();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  throw Error("'" + s + "' is not a number");
}

json vec3(const glm::dvec3& v) { return json::array({number(v.x), number(v.y), number(v.z)}); }
glm::dvec3 vec3From(const json& j) { return {numberFrom(j.at(0)), numberFrom(j.at(1)), numberFrom(j.at(2))}; }

json statsJson(const PartitionStats& s) {
  return {{"source_cells", s.sourceCells},       {"source_vertices", s.sourceVertices},
          {"cells", s.cells},                    {"vertices", s.vertices},
          {"cut_cells", s.cutCells},             {"new_vertices", s.newVertices},
          {"snapped_vertices", s.snappedVertices}, {"slivers", s.slivers},
          {"min_shape_ratio", number(s.minShapeRatio)},  {"over_budget", s.overBudget},
          {"seconds", s.seconds}};
}

PartitionStats statsFrom(const json& j) {
  PartitionStats s;
  s.sourceCells = j.at("source_cells");
  s.sourceVertices = j.at("source_vertices");
  s.cells = j.at("cells");
  s.vertices = j.at("vertices");
  s.cutCells = j.at("cut_cells");
  s.newVertices = j.at("new_vertices");
  s.snappedVertices = j.at("snapped_vertices");
  s.slivers = j.at("slivers");
  s.minShapeRatio = numberFrom(j.at("min_shape_ratio"));
  s.overBudget = j.at("over_budget");
  s.seconds = j.at("seconds");
  return s;
}

}  // namespace ptvr::bricks::format
