#include "io/Plot3dReader.h"

#include <algorithm>
#include <sstream>

#include <vtkMultiBlockDataSet.h>
#include <vtkMultiBlockPLOT3DReader.h>
#include <vtkNew.h>

#include "io/InputChecks.h"
#include "io/MeshAssembly.h"
#include "io/Plot3dLayout.h"
#include "io/VtkCapture.h"

namespace ptvr::io {

TetMesh readPlot3d(const std::string& path, const ReadOptions& options) {
  noTimeSteps(path, options);
  const Plot3dLayout layout = detectPlot3dLayout(path);
  VtkCapture capture;
  vtkNew<vtkMultiBlockPLOT3DReader> reader;
  capture.watch(reader);
  reader->SetXYZFileName(path.c_str());
  if (!options.qFile.empty()) reader->SetQFileName(options.qFile.c_str());
  reader->AutoDetectFormatOff();
  reader->BinaryFileOn();
  reader->SetMultiGrid(layout.multiGrid);
  reader->SetHasByteCount(layout.byteCount);
  reader->SetIBlanking(layout.iblank);
  reader->SetDoublePrecision(layout.doublePrecision);
  reader->TwoDimensionalGeometryOff();
  if (layout.bigEndian)
    reader->SetByteOrderToBigEndian();
  else
    reader->SetByteOrderToLittleEndian();
  // firstArrayOnly: the first array is Density (VTK derives it before anything else), so
  // no Pressure; VTK's reader still reads the whole q file and derives the others.
  const bool all = options.arrays.empty() && !options.firstArrayOnly;
  if (!options.qFile.empty() &&
      (all || std::find(options.arrays.begin(), options.arrays.end(), "Pressure") != options.arrays.end()))
    reader->AddFunction(110);  // pressure, from density, momentum and energy (gamma 1.4)
  reader->Update();
  capture.check("readPlot3d", path);
  auto pieces = leaves(reader->GetOutput(), path, options, capture);
  std::ostringstream label;
  label << "PLOT3D (" << (layout.bigEndian ? "big" : "little") << "-endian, "
        << (layout.doublePrecision ? "double" : "single") << " precision, "
        << (layout.byteCount ? "Fortran records" : "whole-file binary") << ", "
        << layout.blocks << (layout.blocks == 1 ? " block" : " blocks")
        << (layout.iblank ? ", iblank" : ", no iblank") << ")";
  TetMesh mesh = assemble(pieces, path, label.str(), false);
  if (!options.qFile.empty()) mesh.readerNotes.push_back("q file: " + options.qFile);
  checkRequestedArrays(mesh, options,
                       {"Density", "StagnationEnergy", "Momentum", "Momentum_X", "Momentum_Y",
                        "Momentum_Z", "Pressure"});
  if (!options.qFile.empty())
    noteFirstArrayOnly(mesh, options, {"Density", "StagnationEnergy", "Momentum", "Pressure"},
                       "; no Pressure computed, but VTK's PLOT3D reader reads the whole q file");
  addWarnings(capture, mesh);
  return mesh;
}

}  // namespace ptvr::io
