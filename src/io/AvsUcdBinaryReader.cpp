#include "io/AvsUcdBinaryReader.h"

#include <vtkAVSucdReader.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>

#include "io/MeshAssembly.h"
#include "io/VtkCapture.h"

namespace ptvr::io {

TetMesh readAvsUcdBinary(const std::string& path, const ReadOptions& options) {
  VtkCapture capture;
  vtkNew<vtkAVSucdReader> reader;
  capture.watch(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  capture.check("readInp", path);
  auto pieces = leaves(reader->GetOutput(), path, options, capture);
  TetMesh mesh = assemble(pieces, path, "AVS UCD binary (.inp)", false);
  checkRequestedArrays(mesh, options, pointArrayNames(reader->GetOutput()));
  noteFirstArrayOnly(mesh, options, pointArrayNames(reader->GetOutput()),
                     "; VTK's binary UCD reader reads every array, the others were dropped");
  addWarnings(capture, mesh);
  return mesh;
}

}  // namespace ptvr::io
