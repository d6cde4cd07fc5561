#include "io/MeshAssembly.h"

#include <algorithm>
#include <map>
#include <set>

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataSet.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include "core/Error.h"
#include "io/InputChecks.h"
#include "io/NumberFormat.h"
#include "io/VtkCapture.h"

namespace ptvr::io {

void noteFirstArrayOnly(TetMesh& mesh, const ReadOptions& options, const std::vector<std::string>& inFile,
                        const std::string& how) {
  if (!firstArrayOnly(options)) return;
  std::size_t n = 0;
  for (const auto& name : inFile) n += bookkeepingArray(name) ? 0 : 1;
  if (n <= 1 || mesh.arrays.empty()) return;
  mesh.readerNotes.push_back("point arrays loaded: 1 of " + std::to_string(n) + " ('" +
                             mesh.arrays[0].name + "', the first; --array picks another)" + how);
}

TetMesh assemble(std::vector<Piece>& pieces, const std::string& path, const std::string& label,
                 bool sharedPoints) {
  TetMesh mesh;
  mesh.sourcePath = path;
  std::vector<glm::dvec3> world;
  std::map<int, std::size_t> cellTypes;
  std::size_t splitCells = 0, splitTets = 0, blankedPoints = 0, blankedCells = 0;
  for (std::size_t b = 0; b < pieces.size(); ++b) {
    Piece& p = pieces[b];
    const auto base = static_cast<std::uint32_t>(sharedPoints ? 0 : world.size());
    if (b == 0 || !sharedPoints) {
      if (b == 0) {
        world = std::move(p.world);
        mesh.arrays = std::move(p.arrays);
      } else {
        world.insert(world.end(), p.world.begin(), p.world.end());
        if (p.arrays.size() != mesh.arrays.size())
          throw Error("readMesh: " + path + ": block " + std::to_string(b) +
                      " has a different set of point arrays than block 0");
        for (std::size_t a = 0; a < p.arrays.size(); ++a)
          mesh.arrays[a].values.insert(mesh.arrays[a].values.end(), p.arrays[a].values.begin(),
                                       p.arrays[a].values.end());
      }
    } else if (p.world.size() != world.size()) {
      throw Error("readMesh: " + path + ": block " + std::to_string(b) + " has " +
                  std::to_string(p.world.size()) + " points, block 0 has " +
                  std::to_string(world.size()));
    }
    if (b == 0) {
      mesh.tets = std::move(p.tets);  // base 0: nothing to shift
    } else {
      mesh.tets.reserve(mesh.tets.size() + p.tets.size());
      for (auto t : p.tets) {
        for (auto& v : t) v += base;
        mesh.tets.push_back(t);
      }
    }
    for (const auto& [type, n] : p.cellTypes) cellTypes[type] += n;
    splitCells += p.splitCells;
    splitTets += p.splitTets;
    blankedPoints += p.blankedPoints;
    blankedCells += p.blankedCells;
  }
  if (world.empty()) throw Error("readMesh: " + path + ": the file holds no points");
  if (mesh.tets.empty()) throw Error("readMesh: " + path + ": the file holds no cells");
  setWorldPositionsKeepingNonFinite(mesh, std::move(world));

  mesh.readerNotes.push_back("format: " + label);
  mesh.readerNotes.push_back("cells in file: " + countList(cellTypes) +
                             (pieces.size() > 1 ? " in " + std::to_string(pieces.size()) + " blocks" : ""));
  if (splitCells > 0) {
    std::map<int, std::size_t> split;
    for (const auto& [type, n] : cellTypes)
      if (splittable(type)) split[type] = n;
    mesh.readerNotes.push_back(countList(split) + " split into " + withCommas(splitTets) +
                               " tetrahedra" + (pieces[0].structured
                                   ? " (alternating 5-tet split of the structured grid)"
                                   : " (VTK ordered triangulator)"));
  }
  if (blankedPoints > 0)
    mesh.readerNotes.push_back("iblank: " + withCommas(blankedPoints) +
                               (blankedPoints == 1 ? " point" : " points") + " blanked (iblank 0); " +
                               withCommas(blankedCells) + (blankedCells == 1 ? " cell" : " cells") +
                               " using them dropped");
  return mesh;
}

void addWarnings(const VtkCapture& capture, TetMesh& mesh) {
  std::set<std::string> seen;
  for (const auto& w : capture.messages.warnings)
    if (!w.empty() && seen.insert(w).second && seen.size() <= 5)
      mesh.readerNotes.push_back("VTK warning: " + w);
}

std::vector<std::string> pointArrayNames(vtkDataObject* data) {
  std::vector<std::string> names;
  auto* ds = vtkDataSet::SafeDownCast(data);
  if (!ds || !ds->GetPointData()) return names;
  vtkPointData* pd = ds->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
    if (const char* n = pd->GetArrayName(i)) names.emplace_back(n);
  return names;
}

void checkRequestedArrays(const TetMesh& mesh, const ReadOptions& options,
                          const std::vector<std::string>& available) {
  for (const auto& want : options.arrays) {
    const bool found = std::any_of(mesh.arrays.begin(), mesh.arrays.end(), [&](const PointArray& a) {
      return a.name == want || a.name.rfind(want + "_", 0) == 0;
    });
    if (found) continue;
    std::string names;
    for (const auto& a : available) appendItem(names, a);
    throw Error("readMesh: " + mesh.sourcePath + ": no point array '" + want + "'; the file has: " +
                (names.empty() ? "(none)" : names));
  }
}

std::vector<Piece> leaves(vtkDataObject* data, const std::string& path, const ReadOptions& options,
                          VtkCapture& capture) {
  std::vector<Piece> pieces;
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(data)) {
    auto it = vtk::TakeSmartPointer(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      if (auto* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
        if (ds->GetNumberOfPoints() > 0) pieces.push_back(convertDataSet(ds, path, options, capture));
  } else if (auto* ds = vtkDataSet::SafeDownCast(data)) {
    pieces.push_back(convertDataSet(ds, path, options, capture));
  }
  if (pieces.empty()) throw Error("readMesh: " + path + ": the file holds no grid");
  return pieces;
}

TetMesh meshFromCells(const CellSoup& cells, const std::string& path, const std::string& label,
                      const ReadOptions& options) {
  VtkCapture capture;
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(vtkIdType(cells.points.size()));
  for (std::size_t v = 0; v < cells.points.size(); ++v)
    points->SetPoint(vtkIdType(v), cells.points[v].x, cells.points[v].y, cells.points[v].z);
  grid->SetPoints(points);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(vtkIdType(cells.offsets.size()));
  for (std::size_t i = 0; i < cells.offsets.size(); ++i) offsets->SetValue(vtkIdType(i), cells.offsets[i]);
  connectivity->SetNumberOfValues(vtkIdType(cells.connectivity.size()));
  for (std::size_t i = 0; i < cells.connectivity.size(); ++i)
    connectivity->SetValue(vtkIdType(i), cells.connectivity[i]);
  vtkNew<vtkCellArray> cellArray;
  cellArray->SetData(offsets, connectivity);
  vtkNew<vtkUnsignedCharArray> types;
  types->SetNumberOfValues(vtkIdType(cells.types.size()));
  for (std::size_t i = 0; i < cells.types.size(); ++i)
    types->SetValue(vtkIdType(i), static_cast<unsigned char>(cells.types[i]));
  grid->SetCells(types, cellArray);

  std::vector<Piece> pieces{convertDataSet(grid, path, options, capture)};
  TetMesh mesh = assemble(pieces, path, label, false);
  std::vector<std::string> available;
  for (const auto& a : cells.arrays) {
    available.push_back(a.name);
    const auto us = a.name.rfind('_');
    const std::string base = us == std::string::npos ? a.name : a.name.substr(0, us);
    if (wanted(a.name, base, options)) mesh.arrays.push_back(a);
  }
  checkRequestedArrays(mesh, options, available);
  addWarnings(capture, mesh);
  return mesh;
}

}  // namespace ptvr::io
