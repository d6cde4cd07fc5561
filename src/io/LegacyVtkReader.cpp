#include "io/LegacyVtkReader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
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

namespace {

bool isNumber(const std::string& token) {
  if (token.empty()) return false;
  char* end = nullptr;
  (void)std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size();
}

}  // namespace

void checkLegacyVtkHeader(const std::string& path, double size, const std::string& head) {
  std::istringstream lines(head);
  std::string line;
  int lineNo = 0;
  bool ascii = false;
  // The classic cell list of an ASCII file: the numbers after "CELLS n size", counted up
  // to the next keyword, must be `size` of them. VTK's reader reads past a short list into
  // memory it never set (a different mesh from run to run), so it is checked here.
  bool counting = false;
  double declared = 0, counted = 0;
  std::string cellsAt;
  const auto endList = [&] {
    if (counting && counted != declared)
      throw Error("readVtk: " + path + ": " + cellsAt + " declares " + std::to_string(std::llround(declared)) +
                  " numbers in the cell list, but " + std::to_string(std::llround(counted)) +
                  " follow: a corrupt or truncated file");
    counting = false;
  };
  while (std::getline(lines, line) && lineNo < 100000) {
    ++lineNo;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    // VTK reads keywords in any case.
    std::transform(key.begin(), key.end(), key.begin(), [](unsigned char ch) { return char(std::toupper(ch)); });
    if (lineNo == 3) ascii = key == "ASCII";
    if (counting) {
      if (key.empty()) continue;
      if (isNumber(key)) {
        counted += 1;
        for (std::string token; ls >> token;) counted += 1;
        continue;
      }
      if (key == "OFFSETS" || key == "CONNECTIVITY")
        counting = false;  // VTK 5.1's layout: no classic list
      else
        endList();
    }
    double a = 0, b = 0, c = 0;
    const std::string at = "line " + std::to_string(lineNo) + " (" + printable(line, 60) + ")";
    if (key == "POINTS" && (ls >> a)) {
      if (3 * a > size) refuseHeaderCount(path, size, at, 3 * a, size);
    } else if (key == "CELLS" && (ls >> a >> b)) {
      if (b > size || a > size) refuseHeaderCount(path, size, at, std::max(a, b), size);
      // The classic layout only (VTK 5.1's OFFSETS and CONNECTIVITY follow otherwise).
      counting = ascii;
      declared = b;
      counted = 0;
      cellsAt = at;
    } else if ((key == "CELL_TYPES" || key == "POINT_DATA" || key == "CELL_DATA") && (ls >> a)) {
      if (a > size) refuseHeaderCount(path, size, at, a, size);
    } else if (key == "DIMENSIONS" && (ls >> a >> b >> c)) {
      if (a * b * c > size) refuseHeaderCount(path, size, at, a * b * c, size);
    }
  }
  // A list that runs to the end of what was read is checked only when that is the file.
  if (counting && double(head.size()) >= size && lines.eof()) endList();
}

}  // namespace ptvr::io
