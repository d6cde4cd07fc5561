#include "io/LegacyVtkReader.h"

#include <algorithm>
#include <sstream>

#include <vtkDataSet.h>
#include <vtkDataSetReader.h>
#include <vtkNew.h>

#include "core/Error.h"
#include "io/InputChecks.h"
#include "io/MeshAssembly.h"
#include "io/MeshFormats.h"
#include "io/NumberFormat.h"
#include "io/VtkCapture.h"

namespace ptvr::io {

TetMesh readLegacyVtk(const std::string& path, const ReadOptions& options) {
  noTimeSteps(path, options);
  VtkCapture capture;
  vtkNew<vtkDataSetReader> reader;
  capture.watch(reader);
  reader->SetFileName(path.c_str());
  reader->ReadAllScalarsOn();
  reader->ReadAllVectorsOn();
  reader->ReadAllFieldsOn();
  reader->Update();
  capture.check("readVtk", path);
  vtkDataObject* out = reader->GetOutputDataObject(0);
  if (!out || !vtkDataSet::SafeDownCast(out))
    throw Error("readVtk: " + path + ": not a VTK legacy data set VTK can read");
  auto pieces = leaves(out, path, options, capture);
  TetMesh mesh = assemble(pieces, path, "VTK legacy (.vtk)", false);
  checkRequestedArrays(mesh, options, pointArrayNames(out));
  noteFirstArrayOnly(mesh, options, pointArrayNames(out),
                     "; VTK's legacy reader parses every array, the others were dropped");
  addWarnings(capture, mesh);
  return mesh;
}

void checkLegacyVtkHeader(const std::string& path, double size, const std::string& head) {
  std::istringstream lines(head);
  std::string line;
  int lineNo = 0;
  while (std::getline(lines, line) && lineNo < 100000) {
    ++lineNo;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    double a = 0, b = 0, c = 0;
    const std::string at = "line " + std::to_string(lineNo) + " (" + printable(line, 60) + ")";
    if (key == "POINTS" && (ls >> a)) {
      if (3 * a > size) refuseHeaderCount(path, size, at, 3 * a, size);
    } else if (key == "CELLS" && (ls >> a >> b)) {
      if (b > size || a > size) refuseHeaderCount(path, size, at, std::max(a, b), size);
    } else if ((key == "CELL_TYPES" || key == "POINT_DATA" || key == "CELL_DATA") && (ls >> a)) {
      if (a > size) refuseHeaderCount(path, size, at, a, size);
    } else if (key == "DIMENSIONS" && (ls >> a >> b >> c)) {
      if (a * b * c > size) refuseHeaderCount(path, size, at, a * b * c, size);
    }
  }
}

}  // namespace ptvr::io
