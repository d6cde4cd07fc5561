#include "io/PvtuReader.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <vtkDataArraySelection.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "core/Error.h"
#include "io/InputChecks.h"
#include "io/MeshAssembly.h"
#include "io/VtkCapture.h"
#include "io/VtuReader.h"

namespace ptvr::io {

namespace {

}  // namespace

// The piece files the header names, relative to it. VTK would skip a missing piece with a
// warning (and draw a hole): here it is an Error naming the file.
std::vector<std::string> pvtuPieces(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const std::string header = text.str();
  std::vector<std::string> pieces;
  const std::regex piece(R"re(<Piece[^>]*\bSource\s*=\s*"([^"]*)")re");
  for (auto it = std::sregex_iterator(header.begin(), header.end(), piece); it != std::sregex_iterator(); ++it)
    pieces.push_back((std::filesystem::path(path).parent_path() / (*it)[1].str()).string());
  if (pieces.empty()) throw Error("readPvtu: " + path + ": the header names no <Piece Source=...> file");
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(pieces[i], ec))
      throw Error("readPvtu: " + path + ": piece " + std::to_string(i) + ", " + pieces[i] + ", is missing");
  }
  return pieces;
}

TetMesh readPvtu(const std::string& path, const ReadOptions& options) {
  noTimeSteps(path, options);
  const std::vector<std::string> pieces = pvtuPieces(path);
  VtkCapture capture;
  vtkNew<vtkXMLPUnstructuredGridReader> reader;
  capture.watch(reader);
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  capture.check("readPvtu", path);
  std::vector<std::string> available;
  (void)selectPointArrays(reader->GetPointDataArraySelection(), options, available);
  reader->GetCellDataArraySelection()->DisableAllArrays();
  reader->UpdatePiece(0, 1, 0);  // every piece, in one output
  try {
    capture.check("readPvtu", path);
  } catch (const Error&) {
    // VTK's message does not say which piece: read them one by one for the one at fault.
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      try {
        (void)readVtu(pieces[i], options);
      } catch (const Error& e) {
        throw Error("readPvtu: " + path + ": piece " + std::to_string(i) + " cannot be read: " + e.what());
      }
    }
    throw;
  }
  auto parts = leaves(reader->GetOutput(), path, options, capture);
  TetMesh mesh = assemble(parts, path, "VTK XML parallel unstructured grid (.pvtu)", false);
  checkRequestedArrays(mesh, options, available);
  noteFirstArrayOnly(mesh, options, available, "");
  const std::size_t welded = weldCoincidentVertices(mesh);
  mesh.readerNotes.push_back("pieces: " + std::to_string(pieces.size()) + " joined; " + std::to_string(welded) +
                             " copies of boundary points welded");
  addWarnings(capture, mesh);
  return mesh;
}

TetMesh readPiecesInOrder(const std::vector<std::string>& files, const ReadOptions& options,
                          const std::function<glm::dvec3(const Bounds&)>& chooseOrigin) {
  std::vector<glm::dvec3> world;
  std::vector<Tet> tets;
  std::vector<PointArray> arrays;
  for (const std::string& file : files) {
    VtkCapture capture;
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    capture.watch(reader);
    reader->SetFileName(file.c_str());
    reader->UpdateInformation();
    capture.check("readPvtu", file);
    std::vector<std::string> available;
    (void)selectPointArrays(reader->GetPointDataArraySelection(), options, available);
    reader->GetCellDataArraySelection()->DisableAllArrays();
    reader->Update();
    capture.check("readPvtu", file);
    for (Piece& piece : leaves(reader->GetOutput(), file, options, capture)) {
      const auto base = std::uint32_t(world.size());
      if (arrays.empty() && world.empty())
        for (const PointArray& a : piece.arrays) arrays.push_back({a.name, {}, 0});
      if (piece.arrays.size() != arrays.size())
        throw Error("readPvtu: " + file + ": its point arrays differ from the first piece's");
      for (std::size_t a = 0; a < arrays.size(); ++a) {
        if (piece.arrays[a].name != arrays[a].name)
          throw Error("readPvtu: " + file + ": its point arrays differ from the first piece's");
        arrays[a].values.insert(arrays[a].values.end(), piece.arrays[a].values.begin(), piece.arrays[a].values.end());
      }
      world.insert(world.end(), piece.world.begin(), piece.world.end());
      for (Tet t : piece.tets) {
        for (auto& v : t) v += base;
        tets.push_back(t);
      }
    }
  }
  Bounds bounds;
  for (const glm::dvec3& p : world) bounds.extend(p);
  const glm::dvec3 origin = chooseOrigin(bounds);
  // The vertices in the order of their offsets, then values: the same for every rank.
  std::vector<glm::vec3> local(world.size());
  for (std::size_t v = 0; v < world.size(); ++v) local[v] = glm::vec3(world[v] - origin);
  std::vector<std::uint32_t> order(world.size());
  for (std::uint32_t v = 0; v < order.size(); ++v) order[v] = v;
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    for (int k = 0; k < 3; ++k)
      if (local[a][k] != local[b][k]) return local[a][k] < local[b][k];
    for (const PointArray& arr : arrays)
      if (arr.values[a] != arr.values[b]) return arr.values[a] < arr.values[b];
    return a < b;
  });
  std::vector<std::uint32_t> rank(order.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) rank[order[i]] = i;
  TetMesh mesh;
  mesh.origin = origin;
  mesh.sourcePath = files.empty() ? "<no pieces>" : files.front();
  mesh.positions.resize(world.size());
  for (std::size_t v = 0; v < world.size(); ++v) mesh.positions[rank[v]] = local[v];
  for (const PointArray& a : arrays) {
    PointArray sorted{a.name, std::vector<float>(a.values.size()), 0};
    for (std::size_t v = 0; v < a.values.size(); ++v) sorted.values[rank[v]] = a.values[v];
    mesh.arrays.push_back(std::move(sorted));
  }
  for (Tet& t : tets)
    for (auto& v : t) v = rank[v];
  mesh.tets = std::move(tets);
  weldCoincidentVertices(mesh);  // keeps the order: the first of each group stays
  return mesh;
}

}  // namespace ptvr::io
