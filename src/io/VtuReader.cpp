#include "io/VtuReader.h"

#include <cstdlib>
#include <cstring>

#include <vtkDataArraySelection.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "io/InputChecks.h"
#include "io/MeshAssembly.h"
#include "io/MappedFile.h"
#include "io/MeshFormats.h"
#include "io/NumberFormat.h"
#include "io/VtkCapture.h"
#include "io/VtuAppendedReader.h"

namespace ptvr::io {

std::string selectPointArrays(vtkDataArraySelection* sel, const ReadOptions& options,
                              std::vector<std::string>& available) {
  available.clear();
  for (int i = 0; i < sel->GetNumberOfArrays(); ++i) available.push_back(sel->GetArrayName(i));
  if (!options.arrays.empty()) {
    sel->DisableAllArrays();
    for (const auto& a : options.arrays) {
      sel->EnableArray(a.c_str());
      // A component name such as "V_X" needs the vector "V".
      const auto us = a.rfind('_');
      if (us != std::string::npos) sel->EnableArray(a.substr(0, us).c_str());
    }
  }
  // firstArrayOnly: only the first name that is no bookkeeping; the reader then never
  // decodes the others.
  if (firstArrayOnly(options))
    for (const auto& name : available)
      if (!bookkeepingArray(name)) {
        sel->DisableAllArrays();
        sel->EnableArray(name.c_str());
        return name;
      }
  return "";
}

TetMesh readVtuWithVtk(const std::string& path, const ReadOptions& options) {
  noTimeSteps(path, options);
  VtkCapture capture;
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  capture.watch(reader);
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  capture.check("readVtu", path);
  std::vector<std::string> available;
  vtkDataArraySelection* sel = reader->GetPointDataArraySelection();
  // firstArrayOnly: should the first array yield nothing numeric (a string array), read
  // them all below and let convertArrays take the first that does, as a full read would.
  const std::string first = selectPointArrays(sel, options, available);
  reader->GetCellDataArraySelection()->DisableAllArrays();
  reader->Update();
  capture.check("readVtu", path);
  auto pieces = leaves(reader->GetOutput(), path, options, capture);
  std::string how;
  if (!first.empty() && pieces[0].arrays.empty() && available.size() > 1) {
    sel->EnableAllArrays();
    reader->Update();
    capture.check("readVtu", path);
    pieces = leaves(reader->GetOutput(), path, options, capture);
    how = " (the first, '" + first + "', is not numeric: every array was read)";
  }
  TetMesh mesh = assemble(pieces, path, "VTK XML unstructured grid (.vtu)", false);
  checkRequestedArrays(mesh, options, available);
  noteFirstArrayOnly(mesh, options, available, how);
  addWarnings(capture, mesh);
  return mesh;
}

TetMesh readVtu(const std::string& path, const ReadOptions& options) {
  noTimeSteps(path, options);
  std::string declined = "the file cannot be mapped";
  {
    const MappedFile file(path);
    if (file.ok()) {
      VtuFastRead fast = readVtuAppended(file.bytes(), path, options);
      if (fast.mesh) {
        fast.mesh->readerNotes.push_back("decoder: ptvr's own (appended raw data" +
                                         std::string(file.bytes().find("compressor=\"vtkZLib") != std::string_view::npos
                                                         ? ", zlib" : "") + ")");
        return std::move(*fast.mesh);
      }
      declined = fast.declined;
    }
  }
  TetMesh mesh = readVtuWithVtk(path, options);
  mesh.readerNotes.push_back("decoder: VTK (ptvr's own reads appended raw data of tetrahedra; this file has " +
                             declined + ")");
  return mesh;
}

void checkVtuHeader(const std::string& path, double size, const std::string& head) {
  const bool compressed = head.find("compressor=") != std::string::npos;
  const double room = compressed ? size * 1100.0 : size;
  for (const char* attr : {"NumberOfPoints=\"", "NumberOfCells=\""}) {
    for (std::size_t at = head.find(attr); at != std::string::npos; at = head.find(attr, at + 1)) {
      const double n = std::atof(head.c_str() + at + std::strlen(attr));
      const double values = attr[8] == 'P' ? 3 * n : n;
      if (values > room) {
        const std::size_t from = at + std::strlen(attr);
        const std::string number = head.substr(from, head.find('"', from) - from);
        refuseHeaderCount(path, size,
                          std::string(attr, std::strlen(attr) - 2) + "=\"" + printable(number, 24) + "\"",
                          values, room);
      }
    }
  }
}

}  // namespace ptvr::io
