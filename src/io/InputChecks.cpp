#include "io/InputChecks.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>

#include "core/Error.h"
#include "io/MeshInfo.h"
#include "io/NumberFormat.h"

namespace ptvr::io {
namespace {

bool finite3(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::string plural(std::size_t n, const char* one, const char* many) {
  return withCommas(n) + " " + (n == 1 ? one : many);
}

struct NonManifold {
  std::size_t faces = 0;
  std::vector<std::uint32_t> firstCells;  // the cells on the first such face
};

// Faces (sorted vertex triples) of cells that do not repeat a vertex, used by more
// than two cells: the same count as TetMesh::quality(), plus the first offender.
NonManifold nonManifoldFaces(const TetMesh& mesh) {
  struct Face {
    std::array<std::uint32_t, 3> v;
    std::uint32_t cell;
  };
  std::vector<Face> faces;
  faces.reserve(4 * mesh.cellCount());
  for (std::uint32_t c = 0; c < mesh.cellCount(); ++c) {
    const Tet& t = mesh.tets[c];
    if (repeatsVertex(t)) continue;
    for (int f = 0; f < 4; ++f) {
      const auto s = faceSlots(f);
      std::array<std::uint32_t, 3> v{t[std::size_t(s[0])], t[std::size_t(s[1])], t[std::size_t(s[2])]};
      std::sort(v.begin(), v.end());
      faces.push_back({v, c});
    }
  }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) {
    return a.v != b.v ? a.v < b.v : a.cell < b.cell;
  });
  NonManifold out;
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].v == faces[i].v) ++j;
    if (j - i > 2) {
      if (out.faces == 0)
        for (std::size_t k = i; k < j; ++k) out.firstCells.push_back(faces[k].cell);
      ++out.faces;
    }
    i = j;
  }
  return out;
}

// Each cell's vertex set (its vertices sorted) with its id, sorted: cells with the same
// vertex set are adjacent, the earliest first.
std::vector<std::pair<Tet, std::uint32_t>> cellsByVertexSet(const std::vector<Tet>& tets) {
  std::vector<std::pair<Tet, std::uint32_t>> sorted(tets.size());
  for (std::uint32_t c = 0; c < tets.size(); ++c) {
    Tet s = tets[c];
    std::sort(s.begin(), s.end());
    sorted[c] = {s, c};
  }
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

// Cells with the same vertex set as an earlier cell: count and the first (cell, earlier).
std::pair<std::size_t, std::pair<std::uint32_t, std::uint32_t>> duplicateCells(const std::vector<Tet>& tets) {
  const std::vector<std::pair<Tet, std::uint32_t>> sorted = cellsByVertexSet(tets);
  std::size_t n = 0;
  std::pair<std::uint32_t, std::uint32_t> first{0, 0};
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i].first == sorted[i - 1].first) {
      std::size_t j = i;  // the run's first cell is the earliest
      while (j > 0 && sorted[j - 1].first == sorted[i].first) --j;
      if (n++ == 0 || sorted[i].second < first.first) first = {sorted[i].second, sorted[j].second};
    }
  return {n, first};
}

using DuplicateCount = std::pair<std::size_t, std::pair<std::uint32_t, std::uint32_t>>;

// Whether two cells may have the same vertex set, from the adjacency the quality counts
// built anyway: exactly two copies are each other's neighbour across all four faces,
// three or more make those faces non-manifold, and cells that repeat a vertex take no
// part in the adjacency. Otherwise there is no duplicate, and the sort of every cell's
// vertex set that finds them (a tenth of a second per million cells) is skipped.
bool mayHaveDuplicateCells(const TetMesh& mesh) {
  const MeshQuality& q = mesh.quality();
  if (q.repeatedVertexCells > 0 || q.nonManifoldFaces > 0) return true;
  for (const auto& n : mesh.neighbors())
    if (n[0] >= 0 && n[0] == n[1] && n[1] == n[2] && n[2] == n[3]) return true;
  return false;
}

std::string cellList(const std::vector<std::uint32_t>& cells) {
  std::string s;
  for (auto c : cells) appendItem(s, std::to_string(c));
  return s;
}

// A vertex whose coordinate or value is not finite: "vertex 7 has a non-finite value in
// point array 'p' (nan)" for messages; "" when the vertex is fine.
std::string nonFiniteReason(const TetMesh& mesh, std::uint32_t v) {
  // The common case first, without a stream: constructing one per vertex cost more than
  // the whole adjacency build on a 1M-tet mesh.
  bool fine = finite3(mesh.positions[v]);
  for (const auto& a : mesh.arrays) fine = fine && (v >= a.values.size() || std::isfinite(a.values[v]));
  if (fine) return {};
  std::ostringstream os;
  if (!finite3(mesh.positions[v])) {
    os << "vertex " << v << " has a non-finite coordinate (or one too large for a float offset "
       << "from the mesh's centre)";
    return os.str();
  }
  for (const auto& a : mesh.arrays)
    if (v < a.values.size() && !std::isfinite(a.values[v])) {
      os << "point array '" << a.name << "' is not finite at vertex " << v << " (" << a.values[v] << ")";
      return os.str();
    }
  return {};
}

// Without --sanitize: errors for what cannot be drawn, warnings for what can.
void checkOnly(TetMesh& mesh, const std::string& where) {
  std::size_t bad = 0;
  std::string first;
  for (std::uint32_t v = 0; v < mesh.vertexCount(); ++v) {
    std::string why = nonFiniteReason(mesh, v);
    if (why.empty()) continue;
    if (bad++ == 0) first = std::move(why);
  }
  if (bad > 0)
    throw Error(where + ": " + first +
                (bad > 1 ? " (and " + plural(bad - 1, "more vertex", "more vertices") + ")" : "") +
                "; --sanitize drops the cells that use such vertices");

  // The counts come from TetMesh::quality(), which the mesh caches for `info` and the
  // renderers anyway; the first offender is looked up only when there is one.
  const MeshQuality& q = mesh.quality();
  if (q.repeatedVertexCells > 0) {
    std::uint32_t c = 0;
    while (c + 1 < mesh.cellCount() && !repeatsVertex(mesh.tets[c])) ++c;
    const Tet& t = mesh.tets[c];
    mesh.readerNotes.push_back(
        "warning: " + plural(q.repeatedVertexCells, "cell repeats", "cells repeat") + " a vertex (first: cell " +
        std::to_string(c) + " = " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " +
        std::to_string(t[2]) + " " + std::to_string(t[3]) + "); zero volume, drawn as nothing; "
        "--sanitize drops them");
  }
  if (q.nonManifoldFaces > 0) {
    const NonManifold nm = nonManifoldFaces(mesh);
    mesh.readerNotes.push_back("warning: " + plural(q.nonManifoldFaces, "face is", "faces are") +
                               " shared by more than two cells (first: cells " +
                               cellList(nm.firstCells) +
                               "); overlapping cells: visibility ordering is not exact there");
  }
  if (const auto [n, pair] = mayHaveDuplicateCells(mesh) ? duplicateCells(mesh.tets) : DuplicateCount{}; n > 0)
    mesh.readerNotes.push_back("warning: " + plural(n, "cell has", "cells have") +
                               " the same vertices as an earlier cell (first: cell " +
                               std::to_string(pair.first) + " = cell " + std::to_string(pair.second) +
                               "); drawn twice; --sanitize drops them");
  const auto rep = coincidentVertexGroups(mesh);
  std::size_t dup = 0;
  std::uint32_t firstDup = 0;
  for (std::uint32_t v = 0; v < rep.size(); ++v)
    if (rep[v] != v && dup++ == 0) firstDup = v;
  if (dup > 0)
    mesh.readerNotes.push_back("warning: " + plural(dup, "vertex lies", "vertices lie") +
                               " at the position of another (first: vertex " +
                               std::to_string(firstDup) + " = vertex " +
                               std::to_string(rep[firstDup]) +
                               "); renders, but the cells do not connect there; --sanitize merges "
                               "those with equal values");
  if (q.unusedVertices > 0) {
    std::vector<char> used(mesh.vertexCount(), 0);
    for (const auto& t : mesh.tets)
      for (auto v : t) used[v] = 1;
    mesh.readerNotes.push_back(
        "warning: " + plural(q.unusedVertices, "vertex is", "vertices are") + " used by no cell (first: vertex " +
        std::to_string(std::find(used.begin(), used.end(), 0) - used.begin()) +
        "); --sanitize removes them");
  }
}

// What --sanitize did, counted for its readerNotes.
struct Repairs {
  std::size_t badPosition = 0;
  std::vector<std::size_t> badValue;  // per array
  std::size_t merged = 0, keptApart = 0;
  std::size_t droppedBad = 0, droppedRepeated = 0, droppedDuplicate = 0;
  std::size_t removed = 0, unusedInFile = 0;
};

// 1. Vertices that cannot be drawn: a non-finite coordinate or value.
std::vector<char> undrawableVertices(const TetMesh& mesh, Repairs& r) {
  const std::size_t nv = mesh.vertexCount();
  std::vector<char> bad(nv, 0);
  r.badValue.assign(mesh.arrays.size(), 0);
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (!finite3(mesh.positions[v])) {
      bad[v] = 1;
      ++r.badPosition;
    }
    for (std::size_t a = 0; a < mesh.arrays.size(); ++a)
      if (!std::isfinite(mesh.arrays[a].values[v])) {
        bad[v] = 1;
        ++r.badValue[a];
      }
  }
  return bad;
}

// 2. Coincident vertices with equal values merge into the first: each vertex's target.
std::vector<std::uint32_t> mergeTargets(const TetMesh& mesh, const std::vector<char>& bad, Repairs& r) {
  const std::size_t nv = mesh.vertexCount();
  const auto groups = coincidentVertexGroups(mesh, bad);
  std::vector<std::uint32_t> target(nv);
  std::iota(target.begin(), target.end(), 0u);
  for (std::uint32_t v = 0; v < nv; ++v) {
    const std::uint32_t r0 = groups[v];
    if (r0 == v) continue;
    bool same = true;
    for (const auto& a : mesh.arrays) same = same && a.values[v] == a.values[r0];
    if (same) {
      target[v] = r0;
      ++r.merged;
    } else {
      ++r.keptApart;
    }
  }
  return target;
}

// 1. and 3.: the cells that use no undrawable vertex and, merged, repeat none.
std::vector<Tet> drawableCells(const TetMesh& mesh, const std::vector<char>& bad,
                               const std::vector<std::uint32_t>& target, Repairs& r) {
  std::vector<Tet> kept;
  kept.reserve(mesh.cellCount());
  for (Tet t : mesh.tets) {
    if (bad[t[0]] || bad[t[1]] || bad[t[2]] || bad[t[3]]) {
      ++r.droppedBad;
      continue;
    }
    for (auto& v : t) v = target[v];
    if (repeatsVertex(t)) {
      ++r.droppedRepeated;
      continue;
    }
    kept.push_back(t);
  }
  return kept;
}

// 4. Duplicate cells: the same vertex set, whatever the order; the first stays.
void dropDuplicateCells(std::vector<Tet>& kept, Repairs& r) {
  const std::vector<std::pair<Tet, std::uint32_t>> sorted = cellsByVertexSet(kept);
  std::vector<char> drop(kept.size(), 0);
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i].first == sorted[i - 1].first) {
      drop[sorted[i].second] = 1;
      ++r.droppedDuplicate;
    }
  if (r.droppedDuplicate > 0) {
    std::size_t out = 0;
    for (std::size_t c = 0; c < kept.size(); ++c)
      if (!drop[c]) kept[out++] = kept[c];
    kept.resize(out);
  }
}

// 5. The kept cells become the mesh's, without the vertices none of them uses (the
// undrawable and merged ones among them).
void keepOnly(TetMesh& mesh, std::vector<Tet> kept, Repairs& r) {
  const std::size_t nv = mesh.vertexCount();
  std::vector<char> used(nv, 0);
  for (const auto& t : kept)
    for (auto v : t) used[v] = 1;
  {
    std::vector<char> usedInFile(nv, 0);
    for (const auto& t : mesh.tets)
      for (auto v : t) usedInFile[v] = 1;
    r.unusedInFile = std::size_t(std::count(usedInFile.begin(), usedInFile.end(), 0));
  }
  std::vector<std::uint32_t> remap(nv, 0);
  std::uint32_t next = 0;
  for (std::uint32_t v = 0; v < nv; ++v) {
    remap[v] = next;
    if (used[v]) {
      mesh.positions[next] = mesh.positions[v];
      for (auto& a : mesh.arrays) a.values[next] = a.values[v];
      ++next;
    }
  }
  r.removed = nv - next;
  mesh.positions.resize(next);
  for (auto& a : mesh.arrays) a.values.resize(next);
  for (auto& t : kept)
    for (auto& v : t) v = remap[v];
  mesh.tets = std::move(kept);
  mesh.invalidate();
}

// The "sanitize: ..." notes; an Error when no cell is left.
void noteRepairs(TetMesh& mesh, const Repairs& r, const std::string& where) {
  auto& notes = mesh.readerNotes;
  if (r.badPosition > 0 || r.droppedBad > 0) {
    std::string why;
    if (r.badPosition > 0)
      appendItem(why, plural(r.badPosition, "vertex", "vertices") + " with a non-finite coordinate");
    for (std::size_t a = 0; a < r.badValue.size(); ++a)
      if (r.badValue[a] > 0)
        appendItem(why, plural(r.badValue[a], "vertex", "vertices") + " with a non-finite value in '" +
                            mesh.arrays[a].name + "'");
    notes.push_back("sanitize: dropped " + plural(r.droppedBad, "cell", "cells") + " using " + why);
  }
  if (r.merged > 0 || r.keptApart > 0)
    notes.push_back("sanitize: merged " + plural(r.merged, "coincident vertex", "coincident vertices") +
                    " into the first at its position" +
                    (r.keptApart > 0 ? "; kept " + plural(r.keptApart, "coincident vertex", "coincident vertices") +
                                           " apart (their values differ)"
                                     : std::string()));
  if (r.droppedRepeated > 0)
    notes.push_back("sanitize: dropped " + plural(r.droppedRepeated, "cell that repeats", "cells that repeat") +
                    " a vertex");
  if (r.droppedDuplicate > 0)
    notes.push_back("sanitize: dropped " + plural(r.droppedDuplicate, "cell", "cells") +
                    " with the same vertices as an earlier cell");
  if (r.removed > 0)
    notes.push_back("sanitize: removed " + plural(r.removed, "vertex", "vertices") + " no cell uses (" +
                    withCommas(r.unusedInFile) + " unused in the file)");
  if (notes.empty() || notes.back().rfind("sanitize: ", 0) != 0)
    notes.push_back("sanitize: nothing to repair");
  if (mesh.tets.empty())
    throw Error(where + ": no cells are left after --sanitize (" + withCommas(r.droppedBad) + " used non-finite "
                "vertices, " + withCommas(r.droppedRepeated) + " repeated a vertex)");
}

void sanitize(TetMesh& mesh, const std::string& where) {
  Repairs r;
  const std::vector<char> bad = undrawableVertices(mesh, r);
  const std::vector<std::uint32_t> target = mergeTargets(mesh, bad, r);
  std::vector<Tet> kept = drawableCells(mesh, bad, target, r);
  dropDuplicateCells(kept, r);
  keepOnly(mesh, std::move(kept), r);
  noteRepairs(mesh, r, where);
  const NonManifold nm = nonManifoldFaces(mesh);
  if (nm.faces > 0)
    mesh.readerNotes.push_back("warning: " + plural(nm.faces, "face is", "faces are") +
                               " still shared by more than two cells (first: cells " + cellList(nm.firstCells) +
                               " after --sanitize); --sanitize cannot tell which cell is wrong");
}

}  // namespace

std::size_t weldCoincidentVertices(TetMesh& mesh) {
  Repairs r;
  const std::vector<char> bad(mesh.vertexCount(), 0);
  const std::vector<std::uint32_t> target = mergeTargets(mesh, bad, r);
  if (r.merged == 0) return 0;
  keepOnly(mesh, drawableCells(mesh, bad, target, r), r);
  return r.merged;
}

void setWorldPositionsKeepingNonFinite(TetMesh& mesh, std::vector<glm::dvec3> world) {
  auto finite = [](const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); };
  const auto good = std::find_if(world.begin(), world.end(), finite);
  std::vector<std::uint32_t> nonFinite;
  for (std::uint32_t v = 0; v < world.size(); ++v)
    if (!finite(world[v])) {
      nonFinite.push_back(v);
      world[v] = good == world.end() ? glm::dvec3(0.0) : *good;  // leaves the bounds alone
    }
  mesh.setWorldPositions(world);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (auto v : nonFinite) mesh.positions[v] = glm::vec3(nan);
}

void finishMesh(TetMesh& mesh, const ReadOptions& options, const std::string& function) {
  const std::string where = function + ": " + mesh.sourcePath;
  if (mesh.vertexCount() == 0) throw Error(where + ": the mesh is empty: it has no vertices");
  if (mesh.cellCount() == 0) throw Error(where + ": the mesh is empty: it has no cells");
  for (std::size_t c = 0; c < mesh.cellCount(); ++c)
    for (auto v : mesh.tets[c])
      if (v >= mesh.vertexCount())
        throw Error(where + ": cell " + std::to_string(c) + " has vertex " + std::to_string(v) +
                    ", but the mesh has " + std::to_string(mesh.vertexCount()) + " vertices");
  for (const auto& a : mesh.arrays)
    if (a.values.size() != mesh.vertexCount())
      throw Error(where + ": point array '" + a.name + "' has " + std::to_string(a.values.size()) +
                  " values, but the mesh has " + std::to_string(mesh.vertexCount()) + " vertices");
  if (options.sanitize)
    sanitize(mesh, where);
  else
    checkOnly(mesh, where);
  mesh.validate();
}

void noTimeSteps(const std::string& path, const ReadOptions& options) {
  if (options.timeStep != 0)
    throw Error("readMesh: " + path + ": --time-step " + std::to_string(options.timeStep) +
                ": this file has no time steps");
}

std::string sniffFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[32] = {};
  in.read(head, sizeof head);
  return sniffFormat(std::string_view(head, std::size_t(in.gcount())));
}

std::string sniffFormat(std::string_view h) {
  const std::size_t n = h.size();
  auto starts = [&](std::string_view magic) { return h.substr(0, magic.size()) == magic; };
  if (starts("\x89PNG")) return "a PNG image";
  if (starts("\xff\xd8\xff")) return "a JPEG image";
  if (starts("\x1f\x8b")) return "gzip-compressed data";
  if (starts("PK\x03\x04")) return "a zip archive";
  if (starts("%PDF")) return "a PDF document";
  if (starts("\x89HDF\r\n\x1a\n")) return "an HDF5 file (Exodus II / netCDF-4?)";
  if (starts("CDF\x01") || starts("CDF\x02") || starts("CDF\x05")) return "a netCDF file (Exodus II?)";
  if (starts(std::string_view("\x76\x2f\x31\x01", 4))) return "an OpenEXR image";
  if (starts(std::string_view("II*\0", 4)) || starts(std::string_view("MM\0*", 4))) return "a TIFF image";
  if (starts("# vtk DataFile")) return "a VTK legacy file";
  std::size_t i = 0;
  while (i < n && std::isspace(static_cast<unsigned char>(h[i]))) ++i;
  if (h.substr(i, 5) == "<?xml" || h.substr(i, 8) == "<VTKFile") return "an XML file (VTK XML?)";
  return {};
}

}  // namespace ptvr::io
