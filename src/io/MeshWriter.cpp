#include "io/MeshWriter.h"

#include <filesystem>
#include <set>

#include <unistd.h>

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "core/Error.h"
#include "core/TempFileGuard.h"
#include "io/VtkCapture.h"

namespace ptvr {
namespace {

vtkNew<vtkUnstructuredGrid> toVtk(const TetMesh& mesh) {
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();  // world coordinates: the float offsets alone lose the origin
  points->SetNumberOfPoints(vtkIdType(mesh.vertexCount()));
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
    const glm::dvec3 p = mesh.worldPosition(static_cast<std::uint32_t>(v));
    points->SetPoint(vtkIdType(v), p.x, p.y, p.z);
  }
  grid->SetPoints(points);

  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(vtkIdType(mesh.cellCount() + 1));
  connectivity->SetNumberOfValues(vtkIdType(4 * mesh.cellCount()));
  for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
    offsets->SetValue(vtkIdType(c), vtkIdType(4 * c));
    for (int k = 0; k < 4; ++k)
      connectivity->SetValue(vtkIdType(4 * c) + k, vtkIdType(mesh.tets[c][std::size_t(k)]));
  }
  offsets->SetValue(vtkIdType(mesh.cellCount()), vtkIdType(4 * mesh.cellCount()));
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  grid->SetCells(VTK_TETRA, cells);

  for (const auto& a : mesh.arrays) {
    vtkNew<vtkFloatArray> out;
    out->SetName(a.name.c_str());
    out->SetNumberOfValues(vtkIdType(a.values.size()));
    for (std::size_t v = 0; v < a.values.size(); ++v) out->SetValue(vtkIdType(v), a.values[v]);
    grid->GetPointData()->AddArray(out);
  }
  if (!mesh.times.empty()) {
    // The time values the mesh came with, as field data (what VTK writes for a series).
    vtkNew<vtkDoubleArray> times;
    times->SetName("TimeValue");
    for (double t : mesh.times) times->InsertNextValue(t);
    grid->GetFieldData()->AddArray(times);
  }
  return grid;
}

}  // namespace

void writeVtu(const TetMesh& mesh, const std::string& path) {
  namespace fs = std::filesystem;
  mesh.validate();
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const TempFileGuard guard(tmp);  // SIGINT/SIGTERM while writing: the temporary goes too
  auto grid = toVtk(mesh);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  io::VtkCapture capture;
  capture.watch(writer);
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw binary, not base64
  writer->SetCompressorTypeToZLib();
  writer->SetHeaderTypeToUInt64();
  const int ok = writer->Write();
  std::error_code ec;
  if (!ok || !capture.messages.errors.empty()) {
    fs::remove(tmp, ec);
    const std::string why = capture.messages.errors.empty() ? "the writer failed"
                                                            : capture.messages.errors.front();
    throw Error("writeVtu: " + path + ": VTK could not write the file: " + why);
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw Error("writeVtu: " + path + ": cannot move the written file into place: " + ec.message());
  }
}

}  // namespace ptvr
