#include "io/PvtuReader.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <vtkDataArraySelection.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPUnstructuredGridReader.h>

#include "core/Error.h"
#include "io/InputChecks.h"
#include "io/MeshAssembly.h"
#include "io/VtkCapture.h"
#include "io/VtuReader.h"

namespace ptvr::io {

namespace {

// The piece files the header names, relative to it. VTK would skip a missing piece with a
// warning (and draw a hole): here it is an Error naming the file.
std::vector<std::string> pieceFiles(const std::string& path) {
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

}  // namespace

TetMesh readPvtu(const std::string& path, const ReadOptions& options) {
  noTimeSteps(path, options);
  const std::vector<std::string> pieces = pieceFiles(path);
  VtkCapture capture;
  vtkNew<vtkXMLPUnstructuredGridReader> reader;
  capture.watch(reader);
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  capture.check("readPvtu", path);
  std::vector<std::string> available;
  vtkDataArraySelection* sel = reader->GetPointDataArraySelection();
  for (int i = 0; i < sel->GetNumberOfArrays(); ++i) available.push_back(sel->GetArrayName(i));
  if (!options.arrays.empty()) {
    sel->DisableAllArrays();
    for (const auto& a : options.arrays) sel->EnableArray(a.c_str());
  } else if (firstArrayOnly(options)) {
    for (const auto& name : available)
      if (!bookkeepingArray(name)) {
        sel->DisableAllArrays();
        sel->EnableArray(name.c_str());
        break;
      }
  }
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

}  // namespace ptvr::io
