#include "io/OffReader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string_view>

#include "core/Error.h"
#include "io/InputChecks.h"
#include "io/LineScanner.h"
#include "io/NumberFormat.h"

namespace ptvr {

namespace io {

TetMesh parseOffText(std::string text, const std::string& path, const ReadOptions& options) {
  const std::string where = "readOff: " + path;
  if (const std::string other = sniffFormat(std::string_view(text).substr(0, 32)); !other.empty())
    throw Error(where + ": not a tetrahedral .off file: it starts like " + other + " (\"" +
                printable(std::string_view(text).substr(0, 16)) + "\")");
  LineScanner scan(std::move(text), where);

  std::vector<std::string_view> tok;
  if (!scan.next(tok)) scan.failAtEnd("no header line \"nverts ntets\" (the file is empty)");
  if (!tok.empty() && (tok[0] == "OFF" || tok[0] == "COFF" || tok[0] == "NOFF" || tok[0] == "4OFF"))
    scan.fail(std::string(tok[0]) + " starts a Geomview polygon (surface) OFF file; ptvr reads "
              "the tetrahedral .off (\"nverts ntets\", then \"x y z s\" and \"i j k l\" lines)");
  if (tok.size() != 2) scan.fail("expected the header \"nverts ntets\" (2 integers), found " +
                                 std::to_string(tok.size()) + " tokens");
  const long long nv = scan.integer(tok[0], "vertex count");
  const long long nt = scan.integer(tok[1], "tetrahedron count");
  if (nv == 0 || nt == 0)
    scan.fail("the header says " + std::to_string(nv) + " vertices and " + std::to_string(nt) +
              " tetrahedra: the mesh is empty");
  if (nv < 0 || nv > 0xFFFFFFFFll) scan.fail("vertex count " + std::to_string(nv) + " is out of range");
  if (nt < 0) scan.fail("tetrahedron count " + std::to_string(nt) + " is out of range");
  // Storage grows with what the file holds, not with what the header claims: a hostile
  // header cannot ask for terabytes (a line holds at least 8 bytes).
  const std::size_t room = scan.remaining() / 8 + 1;
  const bool nonFinite = options.sanitize;
  const auto nverts = static_cast<std::size_t>(nv), ntets = static_cast<std::size_t>(nt);
  std::vector<glm::dvec3> world;
  world.reserve(std::min(nverts, room));
  PointArray scalar{"scalar", {}, 0};
  scalar.values.reserve(world.capacity());
  for (std::size_t v = 0; v < nverts; ++v) {
    if (!scan.next(tok))
      scan.failAtEnd("expected " + withCommas(nverts) + " vertices, found " + withCommas(v));
    if (tok.size() != 4)
      scan.fail("vertex " + std::to_string(v) + ": expected 4 numbers \"x y z s\", found " +
                std::to_string(tok.size()));
    world.push_back({scan.number(tok[0], "x", nonFinite), scan.number(tok[1], "y", nonFinite),
                     scan.number(tok[2], "z", nonFinite)});
    scalar.values.push_back(static_cast<float>(scan.number(tok[3], "scalar", nonFinite)));
  }

  TetMesh mesh;
  mesh.sourcePath = path;
  mesh.tets.reserve(std::min(ntets, room));
  for (std::size_t c = 0; c < ntets; ++c) {
    if (!scan.next(tok))
      scan.failAtEnd("expected " + withCommas(ntets) + " tetrahedra, found " + withCommas(c));
    if (tok.size() != 4)
      scan.fail("tetrahedron " + std::to_string(c) + ": expected 4 vertex indices, found " +
                std::to_string(tok.size()));
    Tet t{};
    for (int k = 0; k < 4; ++k) {
      const long long i = scan.integer(tok[std::size_t(k)], "vertex index");
      if (i < 0 || i >= nv)
        scan.fail("tetrahedron " + std::to_string(c) + " has vertex " + std::to_string(i) +
                  ", but the mesh has " + std::to_string(nv) + " vertices (0-based)");
      t[std::size_t(k)] = static_cast<std::uint32_t>(i);
    }
    mesh.tets.push_back(t);
  }
  if (scan.next(tok))
    scan.fail("unexpected data after the last of the " + withCommas(mesh.tets.size()) +
              " tetrahedra (does the header undercount?)");

  setWorldPositionsKeepingNonFinite(mesh, std::move(world));
  mesh.arrays.push_back(std::move(scalar));
  mesh.readerNotes.push_back("format: tetrahedral OFF (.off)");
  mesh.readerNotes.push_back("cells in file: " + withCommas(mesh.tets.size()) + " tetrahedra");
  return mesh;
}

}  // namespace io

TetMesh readOff(const std::string& path, const ReadOptions& options) {
  io::noTimeSteps(path, options);
  for (const auto& a : options.arrays)
    if (a != "scalar")
      throw Error("readMesh: " + path + ": no point array '" + a + "'; the file has: scalar");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("readOff: " + path + ": cannot open the file");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  TetMesh mesh = io::parseOffText(std::move(text), path, options);
  io::finishMesh(mesh, options, "readOff");
  return mesh;
}

}  // namespace ptvr
