#include "io/ExodusReader.h"

#include <algorithm>

#include <vtkExodusIIReader.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtk_exodusII.h>

#include "core/Error.h"
#include "io/MeshAssembly.h"
#include "io/VtkCapture.h"

namespace ptvr::io {

TetMesh readExodus(const std::string& path, const ReadOptions& options) {
  // The Exodus library prints its own errors to stderr ("Exodus Library Warning/Error")
  // when verbose; VTK's reader reports the failure through its error output, which
  // VtkCapture turns into the Error, so the library's copy is only noise.
  ex_opts(EX_DEFAULT);
  VtkCapture capture;
  vtkNew<vtkExodusIIReader> reader;
  capture.watch(reader);
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  capture.check("readExodus", path);
  std::vector<std::string> available;
  for (int i = 0; i < reader->GetNumberOfPointResultArrays(); ++i)
    available.push_back(reader->GetPointResultArrayName(i));
  if (firstArrayOnly(options) && !available.empty()) {
    // Only the first node variable is read from the file (all are numeric).
    reader->SetAllArrayStatus(vtkExodusIIReader::NODAL, 0);
    reader->SetPointResultArrayStatus(available[0].c_str(), 1);
  } else if (options.arrays.empty()) {
    reader->SetAllArrayStatus(vtkExodusIIReader::NODAL, 1);
  } else {
    reader->SetAllArrayStatus(vtkExodusIIReader::NODAL, 0);
    for (const auto& name : available) {
      const bool on = std::any_of(options.arrays.begin(), options.arrays.end(), [&](const std::string& a) {
        return a == name || a.rfind(name + "_", 0) == 0;
      });
      if (on) reader->SetPointResultArrayStatus(name.c_str(), 1);
    }
  }
  reader->GenerateObjectIdCellArrayOff();
  reader->GenerateGlobalNodeIdArrayOff();
  reader->GenerateGlobalElementIdArrayOff();
  reader->SetGenerateImplicitElementIdArray(0);
  reader->SetGenerateImplicitNodeIdArray(0);
  // Every element block gets the whole node list, so blocks join without remapping.
  reader->SetSqueezePoints(false);

  std::vector<double> times;
  vtkInformation* info = reader->GetOutputInformation(0);
  if (info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS())) {
    const int n = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    const double* t = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    times.assign(t, t + n);
  }
  const int steps = std::max<int>(1, reader->GetNumberOfTimeSteps());
  if (options.timeStep < 0 || options.timeStep >= steps)
    throw Error("readExodus: " + path + ": --time-step " + std::to_string(options.timeStep) +
                " is out of range: the file has " + std::to_string(steps) + " time step" +
                (steps == 1 ? "" : "s") + " (0.." + std::to_string(steps - 1) + ")");
  reader->SetTimeStep(options.timeStep);
  reader->Update();
  capture.check("readExodus", path);
  auto pieces = leaves(reader->GetOutput(), path, options, capture);
  TetMesh mesh = assemble(pieces, path, "Exodus II", true);
  mesh.times = times;
  if (!times.empty())
    mesh.readerNotes.push_back("time step " + std::to_string(options.timeStep) + " of " +
                               std::to_string(times.size()) + " loaded");
  checkRequestedArrays(mesh, options, available);
  noteFirstArrayOnly(mesh, options, available, "");
  addWarnings(capture, mesh);
  return mesh;
}

}  // namespace ptvr::io
