#include "io/MeshInfo.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <numeric>
#include <sstream>

#include "core/Error.h"
#include "io/MeshReader.h"
#include "io/NumberFormat.h"

namespace ptvr {
namespace {

using io::appendItem;
using io::withCommas;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Collects "label: value" rows and prints them with the values in one column.
class Table {
public:
  void row(std::string label, std::string value) { rows_.push_back({std::move(label), std::move(value)}); }
  // A continuation line under the previous row's value.
  void more(std::string value) { rows_.push_back({"", std::move(value)}); }
  std::string str() const {
    std::size_t width = 0;
    for (const auto& r : rows_) width = std::max(width, r.first.size());
    std::ostringstream os;
    for (const auto& r : rows_) {
      os << r.first << (r.first.empty() ? "  " : ": ") << std::string(width - r.first.size(), ' ')
         << r.second << "\n";
    }
    return os.str();
  }

private:
  std::vector<std::pair<std::string, std::string>> rows_;
};

// A reader note "key: value" -> value, when the key matches.
std::optional<std::string> note(const TetMesh& mesh, const std::string& key) {
  for (const auto& n : mesh.readerNotes)
    if (n.rfind(key + ": ", 0) == 0) return n.substr(key.size() + 2);
  return std::nullopt;
}

}  // namespace

std::vector<std::uint32_t> coincidentVertexGroups(const TetMesh& mesh, std::span<const char> skip) {
  const std::size_t n = mesh.vertexCount();
  // Sort by position (the positions copied beside their ids, so the sort reads memory in
  // order instead of gathering from the mesh); runs of equal positions are coincident,
  // mapped to their first id.
  struct Keyed {
    float x, y, z;
    std::uint32_t v;
    bool samePlace(const Keyed& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  std::vector<Keyed> order;
  order.reserve(n);
  for (std::uint32_t v = 0; v < n; ++v)
    if (skip.empty() || !skip[v]) order.push_back({mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z, v});
  std::sort(order.begin(), order.end(), [](const Keyed& a, const Keyed& b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    if (a.z != b.z) return a.z < b.z;
    return a.v < b.v;
  });
  std::vector<std::uint32_t> rep(n);
  std::iota(rep.begin(), rep.end(), 0u);
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() && order[j].samePlace(order[i])) ++j;
    for (std::size_t k = i; k < j; ++k) rep[order[k].v] = order[i].v;
    i = j;
  }
  return rep;
}

SeamInfo findSeams(const TetMesh& mesh) {
  SeamInfo info;
  const std::size_t n = mesh.vertexCount();
  const std::vector<std::uint32_t> rep = coincidentVertexGroups(mesh);
  for (std::size_t v = 0; v < n; ++v) info.duplicateVertices += rep[v] != v ? 1 : 0;
  if (info.duplicateVertices == 0) return info;

  // Boundary faces whose three vertices all have a coincident twin lie on a seam: the
  // domain continues across them, but the mesh does not connect the two sides (and
  // where the two sides are triangulated differently, as on Oxygen Post's periodic
  // seam, merging the twins would not make them match either).
  std::vector<std::uint32_t> copies(n, 0);
  for (std::size_t v = 0; v < n; ++v) ++copies[rep[v]];
  for (const auto& f : mesh.boundaryFaces()) {
    const auto s = faceSlots(f.face);
    const auto& t = mesh.tets[f.cell];
    bool seam = true;
    for (int k : s) seam = seam && copies[rep[t[std::size_t(k)]]] > 1;
    if (seam) ++info.seamBoundaryFaces;
  }
  return info;
}

std::string describeMesh(const TetMesh& mesh) {
  Table t;
  t.row("path", mesh.sourcePath.empty() ? "(in memory)" : mesh.sourcePath);
  std::string format = note(mesh, "format").value_or("");
  if (format.empty() && !mesh.sourcePath.empty()) {
    try {
      format = detectFormat(mesh.sourcePath);
    } catch (const Error&) {
      format = "unknown";
    }
  }
  t.row("format", format.empty() ? "unknown" : format);
  t.row("vertices", withCommas(mesh.vertexCount()));
  t.row("tetrahedra", withCommas(mesh.cellCount()));
  if (auto cells = note(mesh, "cells in file")) t.row("cells in file", *cells);

  if (mesh.arrays.empty()) {
    t.row("point arrays", "none");
  } else {
    std::size_t width = 0;
    for (const auto& a : mesh.arrays) width = std::max(width, a.name.size());
    for (std::size_t i = 0; i < mesh.arrays.size(); ++i) {
      const auto r = mesh.range(i);
      std::string line = mesh.arrays[i].name + std::string(width - mesh.arrays[i].name.size(), ' ') +
                         "  " + num(r.lo) + " .. " + num(r.hi);
      if (r.constant()) line += "  (CONSTANT: renders as one colour)";
      if (i == 0)
        t.row("point arrays", line);
      else
        t.more(line);
    }
  }
  if (mesh.times.empty()) {
    t.row("time steps", "none");
  } else {
    std::string s = withCommas(mesh.times.size()) + ":";
    for (std::size_t i = 0; i < mesh.times.size() && i < 8; ++i) appendItem(s, num(mesh.times[i]), " ");
    if (mesh.times.size() > 8) s += " ... " + num(mesh.times.back());
    t.row("time steps", s);
  }

  const Bounds& b = mesh.bounds();
  t.row("bounds", "x [" + num(b.lo.x) + ", " + num(b.hi.x) + "]  y [" + num(b.lo.y) + ", " +
                      num(b.hi.y) + "]  z [" + num(b.lo.z) + ", " + num(b.hi.z) + "]");
  t.row("origin", "(" + num(mesh.origin.x) + ", " + num(mesh.origin.y) + ", " + num(mesh.origin.z) +
                      ")  (positions are float offsets from it)");
  const MeshQuality& q = mesh.quality();
  t.row("boundary faces", withCommas(mesh.boundaryFaces().size()));
  t.row("boundary", mesh.boundaryConvex() ? "convex" : "NOT convex (MPVO ordering is not exact)");
  std::string orient = withCommas(q.positive) + " positive, " + withCommas(q.negative) +
                       " negative, " + withCommas(q.degenerate) + " degenerate (zero volume)";
  if (q.positive > 0 && q.negative > 0) orient += "  MIXED orientation";
  t.row("cells by volume", orient);
  t.row("volume", "min " + num(q.minVolume) + ", max " + num(q.maxVolume) + ", mean |v| " +
                      num(q.meanAbsVolume));
  t.row("repeated-vertex cells", withCommas(q.repeatedVertexCells));
  t.row("non-manifold faces", withCommas(q.nonManifoldFaces));
  const SeamInfo seams = findSeams(mesh);
  std::string dup = withCommas(seams.duplicateVertices);
  if (seams.duplicateVertices > 0)
    dup += " coincident with another vertex; " + withCommas(seams.seamBoundaryFaces) +
           " boundary faces lie on such a seam (the domain continues across them)";
  t.row("duplicate vertices", dup);
  t.row("unused vertices", withCommas(q.unusedVertices));
  bool first = true;
  for (const auto& n : mesh.readerNotes) {
    if (n.rfind("format: ", 0) == 0 || n.rfind("cells in file: ", 0) == 0) continue;
    if (first)
      t.row("reader notes", n);
    else
      t.more(n);
    first = false;
  }
  return t.str();
}

}  // namespace ptvr
