#include "io/VtkMeshReader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <vtkAVSucdReader.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellTypes.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataArraySelection.h>
#include <vtkDataSet.h>
#include <vtkDataSetAttributes.h>
#include <vtkDataSetReader.h>
#include <vtkDataSetTriangleFilter.h>
#include <vtkExodusIIReader.h>
#include <vtk_exodusII.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkMultiBlockPLOT3DReader.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "core/Error.h"
#include "io/AvsUcdReader.h"
#include "io/InputChecks.h"
#include "io/Plot3dLayout.h"
#include "io/VtkCapture.h"
#include "io/NumberFormat.h"

namespace ptvr::io {

bool firstArrayOnly(const ReadOptions& options) {
  return options.firstArrayOnly && options.arrays.empty();
}

namespace {

// ---------------------------------------------------------------------------------
// Cell types.

std::string cellTypeName(int type, std::size_t count) {
  const bool one = count == 1;
  switch (type) {
    case VTK_TETRA: return one ? "tetrahedron" : "tetrahedra";
    case VTK_HEXAHEDRON: return one ? "hexahedron" : "hexahedra";
    case VTK_VOXEL: return one ? "voxel" : "voxels";
    case VTK_WEDGE: return one ? "wedge" : "wedges";
    case VTK_PYRAMID: return one ? "pyramid" : "pyramids";
    case VTK_VERTEX: return one ? "vertex cell" : "vertex cells";
    case VTK_POLY_VERTEX: return one ? "poly-vertex" : "poly-vertices";
    case VTK_LINE: return one ? "line" : "lines";
    case VTK_POLY_LINE: return one ? "polyline" : "polylines";
    case VTK_TRIANGLE: return one ? "triangle" : "triangles";
    case VTK_TRIANGLE_STRIP: return one ? "triangle strip" : "triangle strips";
    case VTK_POLYGON: return one ? "polygon" : "polygons";
    case VTK_PIXEL: return one ? "pixel" : "pixels";
    case VTK_QUAD: return one ? "quad" : "quads";
    case VTK_POLYHEDRON: return one ? "polyhedron" : "polyhedra";
    case VTK_EMPTY_CELL: return one ? "empty (blanked) cell" : "empty (blanked) cells";
    default: {
      const char* name = vtkCellTypes::GetClassNameFromTypeId(type);
      std::string s = name ? name : "type " + std::to_string(type);
      if (s.rfind("vtk", 0) == 0) s = s.substr(3);
      return s + " (VTK type " + std::to_string(type) + ")" + (one ? "" : " cells");
    }
  }
}

bool splittable(int type) {
  return type == VTK_HEXAHEDRON || type == VTK_VOXEL || type == VTK_WEDGE || type == VTK_PYRAMID;
}

std::string countList(const std::map<int, std::size_t>& counts) {
  std::string s;
  for (const auto& [type, n] : counts)
    appendItem(s, withCommas(n) + " " + cellTypeName(type, n));
  return s;
}

// ---------------------------------------------------------------------------------
// vtkDataSet -> tetrahedra, positions and arrays.

struct Piece {
  std::vector<glm::dvec3> world;
  std::vector<Tet> tets;
  std::vector<PointArray> arrays;
  std::map<int, std::size_t> cellTypes;  // as in the file
  std::size_t splitCells = 0, splitTets = 0;
  std::size_t blankedPoints = 0, blankedCells = 0;
  bool structured = false;
};

// Names the readers invent for bookkeeping, not data.
bool bookkeepingArray(const std::string& name) {
  return name.rfind("vtk", 0) == 0 || name == "GlobalNodeId" || name == "PedigreeNodeId" ||
         name == "ObjectId" || name == "IBlank";
}

}  // namespace

void noteFirstArrayOnly(TetMesh& mesh, const ReadOptions& options, const std::vector<std::string>& inFile,
                   const std::string& how) {
  if (!firstArrayOnly(options)) return;
  std::size_t n = 0;
  for (const auto& name : inFile) n += bookkeepingArray(name) ? 0 : 1;
  if (n <= 1 || mesh.arrays.empty()) return;
  mesh.readerNotes.push_back("point arrays loaded: 1 of " + std::to_string(n) + " ('" +
                             mesh.arrays[0].name + "', the first; --array picks another)" + how);
}

namespace {


bool wanted(const std::string& name, const std::string& base, const ReadOptions& options) {
  if (options.arrays.empty()) return true;
  for (const auto& a : options.arrays)
    if (a == name || a == base) return true;
  return false;
}

void convertArrays(vtkDataSet* ds, const ReadOptions& options, Piece& piece) {
  vtkPointData* pd = ds->GetPointData();
  const vtkIdType n = ds->GetNumberOfPoints();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i) {
    // firstArrayOnly: the first array that yields something is the one; the readers that
    // can select before reading already left out the rest, the others drop it here.
    if (firstArrayOnly(options) && !piece.arrays.empty()) break;
    vtkDataArray* a = pd->GetArray(i);  // null for string arrays
    if (!a) continue;
    const std::string name = a->GetName() ? a->GetName() : "array" + std::to_string(i);
    if (bookkeepingArray(name)) continue;
    const int nc = a->GetNumberOfComponents();
    if (nc == 1) {
      if (!wanted(name, name, options)) continue;
      PointArray out{name, std::vector<float>(std::size_t(n))};
      for (vtkIdType v = 0; v < n; ++v)
        out.values[std::size_t(v)] = static_cast<float>(a->GetComponent(v, 0));
      piece.arrays.push_back(std::move(out));
      continue;
    }
    // Vectors: magnitude under the array's own name, then one array per component.
    static const char* kAxis[3] = {"_X", "_Y", "_Z"};
    if (nc == 3 && wanted(name, name, options)) {
      PointArray mag{name, std::vector<float>(std::size_t(n))};
      for (vtkIdType v = 0; v < n; ++v) {
        const double x = a->GetComponent(v, 0), y = a->GetComponent(v, 1), z = a->GetComponent(v, 2);
        mag.values[std::size_t(v)] = static_cast<float>(std::sqrt(x * x + y * y + z * z));
      }
      piece.arrays.push_back(std::move(mag));
    }
    for (int c = 0; c < nc; ++c) {
      std::string cname = name;
      if (nc == 3) {
        cname += kAxis[c];
      } else {
        cname += '_';
        cname += std::to_string(c);
      }
      if (!wanted(cname, name, options)) continue;
      PointArray out{cname, std::vector<float>(std::size_t(n))};
      for (vtkIdType v = 0; v < n; ++v)
        out.values[std::size_t(v)] = static_cast<float>(a->GetComponent(v, c));
      piece.arrays.push_back(std::move(out));
    }
  }
}

// Copies the tetrahedra of `grid` (every cell must be a tetrahedron), checking indices.
void copyTets(vtkUnstructuredGrid* grid, const std::string& path, std::vector<Tet>& tets) {
  const vtkIdType np = grid->GetNumberOfPoints();
  vtkCellArray* cells = grid->GetCells();
  tets.reserve(tets.size() + std::size_t(grid->GetNumberOfCells()));
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  vtkIdType c = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++c) {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(size, ids);
    if (size != 4)
      throw Error("readMesh: " + path + ": cell " + std::to_string(c) + " is a tetrahedron with " +
                  std::to_string(size) + " vertices");
    Tet t{};
    for (int k = 0; k < 4; ++k) {
      if (ids[k] < 0 || ids[k] >= np)
        throw Error("readMesh: " + path + ": cell " + std::to_string(c) + " has vertex " +
                    std::to_string(ids[k]) + ", but the mesh has " + std::to_string(np) +
                    " vertices");
      t[std::size_t(k)] = static_cast<std::uint32_t>(ids[k]);
    }
    tets.push_back(t);
  }
}

// Every cell's vertex ids must be in range before a VTK filter touches them (the
// filters do not check and would read out of bounds).
void checkIndices(vtkUnstructuredGrid* grid, const std::string& path) {
  const vtkIdType np = grid->GetNumberOfPoints();
  auto it = vtk::TakeSmartPointer(grid->GetCells()->NewIterator());
  vtkIdType c = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++c) {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(size, ids);
    for (vtkIdType k = 0; k < size; ++k)
      if (ids[k] < 0 || ids[k] >= np)
        throw Error("readMesh: " + path + ": cell " + std::to_string(c) + " has vertex " +
                    std::to_string(ids[k]) + ", but the mesh has " + std::to_string(np) +
                    " vertices");
  }
}

Piece convertDataSet(vtkDataSet* ds, const std::string& path, const ReadOptions& options,
                     VtkCapture& capture) {
  Piece piece;
  const vtkIdType np = ds->GetNumberOfPoints();
  const vtkIdType nc = ds->GetNumberOfCells();
  auto* grid = vtkUnstructuredGrid::SafeDownCast(ds);
  piece.structured = grid == nullptr;
  if (grid && grid->GetCells() == nullptr)
    throw Error("readMesh: " + path + ": the grid has no cell array");

  // Cell types: refuse what cannot be made of tetrahedra, naming a first offender.
  std::map<int, std::size_t> refused;
  vtkIdType firstRefused = -1;
  for (vtkIdType c = 0; c < nc; ++c) {
    const int type = ds->GetCellType(c);
    ++piece.cellTypes[type];
    if (type == VTK_EMPTY_CELL && piece.structured) {
      ++piece.blankedCells;  // a structured cell with a blanked point
    } else if (type != VTK_TETRA && !splittable(type)) {
      ++refused[type];
      if (firstRefused < 0) firstRefused = c;
    }
  }
  if (!refused.empty())
    throw Error("readMesh: " + path + ": ptvr renders tetrahedra (and splits hexahedra, voxels, "
                "wedges and pyramids), but the file has " + countList(refused) + " (first: cell " +
                std::to_string(firstRefused) + ")");

  piece.world.resize(std::size_t(np));
  std::vector<vtkIdType> nonFinite;
  for (vtkIdType v = 0; v < np; ++v) {
    double p[3];
    ds->GetPoint(v, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      if (!options.sanitize) {
        std::ostringstream os;
        os << "readMesh: " << path << ": vertex " << v << " has a non-finite coordinate (" << p[0]
           << ", " << p[1] << ", " << p[2] << "); --sanitize drops the cells that use it";
        throw Error(os.str());
      }
      nonFinite.push_back(v);  // kept as NaN: finishMesh() drops it and its cells
    }
    piece.world[std::size_t(v)] = {p[0], p[1], p[2]};
  }
  convertArrays(ds, options, piece);

  const bool needsSplit = piece.structured || std::any_of(piece.cellTypes.begin(),
      piece.cellTypes.end(), [](const auto& tc) { return splittable(tc.first); });
  if (!needsSplit) {
    if (grid) copyTets(grid, path, piece.tets);
    return piece;
  }
  if (grid) checkIndices(grid, path);
  // The split must not see NaN coordinates (--sanitize let them through): give those
  // points a finite stand-in in a shallow copy; finishMesh() drops them afterwards.
  vtkSmartPointer<vtkDataSet> standIn;
  if (!nonFinite.empty()) {
    auto* ps = vtkPointSet::SafeDownCast(ds);
    if (!ps) throw Error("readMesh: " + path + ": internal: non-finite points in a grid without point coordinates");
    standIn = vtk::TakeSmartPointer(ds->NewInstance());
    standIn->ShallowCopy(ds);
    vtkNew<vtkPoints> points;
    points->DeepCopy(ps->GetPoints());
    glm::dvec3 finite(0.0);
    for (const auto& w : piece.world)
      if (std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z)) {
        finite = w;
        break;
      }
    for (vtkIdType v : nonFinite) points->SetPoint(v, finite.x, finite.y, finite.z);
    vtkPointSet::SafeDownCast(standIn)->SetPoints(points);
    ds = standIn;
  }

  // Structured grids: vtkDataSetTriangleFilter splits each hexahedron into 5 tetrahedra,
  // alternating the split with the parity of (i+j+k) so neighbours agree on the shared
  // face diagonals. Unstructured cells go through vtkOrderedTriangulator, which orders
  // the points by global id, so two cells sharing a quad triangulate it the same way.
  vtkNew<vtkDataSetTriangleFilter> split;
  capture.watch(split);
  split->SetInputData(ds);
  split->Update();
  capture.check("readMesh", path);
  vtkUnstructuredGrid* out = split->GetOutput();
  if (out->GetNumberOfPoints() != np)
    throw Error("readMesh: " + path + ": splitting the cells into tetrahedra changed the number "
                "of points from " + std::to_string(np) + " to " +
                std::to_string(out->GetNumberOfPoints()));
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    if (out->GetCellType(c) != VTK_TETRA)
      throw Error("readMesh: " + path + ": splitting the cells produced a " +
                  cellTypeName(out->GetCellType(c), 1) + " (cell " + std::to_string(c) + ")");
  const std::size_t tetsInFile = piece.cellTypes.count(VTK_TETRA) ? piece.cellTypes[VTK_TETRA] : 0;
  copyTets(out, path, piece.tets);
  for (const auto& [type, n] : piece.cellTypes)
    if (splittable(type)) piece.splitCells += n;
  piece.splitTets = piece.tets.size() - std::min(tetsInFile, piece.tets.size());

  // Blanking: only iblank 0 hides a point. VTK's PLOT3D reader turns a hidden point
  // into hidden cells (the split skips them); the point itself may or may not carry
  // HIDDENPOINT. Drop the cells that use a hidden point, then every point of a blanked
  // grid that no kept cell uses (only blanking makes a structured point unused).
  std::vector<char> hidden(std::size_t(np), 0);
  if (vtkUnsignedCharArray* ghosts = ds->GetPointGhostArray())
    for (vtkIdType v = 0; v < np; ++v)
      if (ghosts->GetValue(v) & vtkDataSetAttributes::HIDDENPOINT) hidden[std::size_t(v)] = 1;
  std::erase_if(piece.tets, [&](const Tet& t) {
    return hidden[t[0]] || hidden[t[1]] || hidden[t[2]] || hidden[t[3]];
  });
  if (piece.structured && (piece.blankedCells > 0 ||
                           std::find(hidden.begin(), hidden.end(), 1) != hidden.end())) {
    std::vector<char> used(std::size_t(np), 0);
    for (const auto& t : piece.tets)
      for (auto v : t) used[v] = 1;
    for (std::size_t v = 0; v < hidden.size(); ++v) hidden[v] = hidden[v] || !used[v];
  }
  piece.blankedPoints = std::size_t(std::count(hidden.begin(), hidden.end(), 1));
  if (piece.blankedPoints > 0) {
    std::vector<std::uint32_t> remap(std::size_t(np), 0);
    std::uint32_t next = 0;
    for (std::size_t v = 0; v < hidden.size(); ++v) {
      remap[v] = next;
      if (!hidden[v]) {
        piece.world[next] = piece.world[v];
        for (auto& a : piece.arrays) a.values[next] = a.values[v];
        ++next;
      }
    }
    piece.world.resize(next);
    for (auto& a : piece.arrays) a.values.resize(next);
    for (auto& t : piece.tets)
      for (auto& v : t) v = remap[v];
  }
  return piece;
}

// Joins pieces (PLOT3D blocks, Exodus element blocks). `sharedPoints`: every piece
// holds the same point list (Exodus without point squeezing), so only cells append.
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
      world.insert(world.end(), p.world.begin(), p.world.end());
      if (b == 0) {
        mesh.arrays = std::move(p.arrays);
      } else {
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
    for (auto t : p.tets) {
      for (auto& v : t) v += base;
      mesh.tets.push_back(t);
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

// Names of the point arrays a VTK data set offers, before any selection.
std::vector<std::string> pointArrayNames(vtkDataObject* data) {
  std::vector<std::string> names;
  auto* ds = vtkDataSet::SafeDownCast(data);
  if (!ds || !ds->GetPointData()) return names;
  vtkPointData* pd = ds->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
    if (const char* n = pd->GetArrayName(i)) names.emplace_back(n);
  return names;
}

// Requested arrays that no reader produced: an error listing what there is.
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

void noTimeSteps(const std::string& path, const ReadOptions& options) {
  if (options.timeStep != 0)
    throw Error("readMesh: " + path + ": --time-step " + std::to_string(options.timeStep) +
                ": this file has no time steps");
}

// ---------------------------------------------------------------------------------
// The readers.

TetMesh readVtu(const std::string& path, const ReadOptions& options) {
  noTimeSteps(path, options);
  VtkCapture capture;
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  capture.watch(reader);
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  capture.check("readVtu", path);
  std::vector<std::string> available;
  vtkDataArraySelection* sel = reader->GetPointDataArraySelection();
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
  // decodes the others. Should it yield nothing numeric (a string array), read them all
  // and let convertArrays take the first that does, as a full read would.
  std::string first;
  if (firstArrayOnly(options))
    for (const auto& name : available)
      if (!bookkeepingArray(name)) {
        first = name;
        break;
      }
  if (!first.empty()) {
    sel->DisableAllArrays();
    sel->EnableArray(first.c_str());
  }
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

TetMesh readAvsUcd(const std::string& path, const ReadOptions& options) {
  noTimeSteps(path, options);
  char first = 0;
  std::ifstream(path, std::ios::binary).get(first);
  if (first != 7) return readAvsUcdAscii(path, options);  // 7: the magic byte of binary UCD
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

}  // namespace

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

namespace {

// VTK's readers are not made for hostile input: check that the file starts the way its
// format does before one of them sees it (a PNG renamed .vtu is an Error naming both).
void checkMagic(const std::string& path, const std::string& format) {
  std::ifstream in(path, std::ios::binary);
  char buf[64] = {};
  in.read(buf, sizeof buf);
  const std::string_view head(buf, std::size_t(in.gcount()));
  const std::string other = sniffFormat(head);
  auto refuse = [&](const char* function, const char* what, const char* expected) {
    throw Error(std::string(function) + ": " + path + ": not " + what + ": it starts " +
                (other.empty() ? std::string("with \"") + printable(head.substr(0, 16)) + "\""
                               : "like " + other + " (\"" + printable(head.substr(0, 16)) + "\")") +
                ", " + expected);
  };
  if (head.empty()) {
    throw Error("readMesh: " + path + ": the file is empty");
  } else if (format == "vtu") {
    if (other.rfind("an XML file", 0) != 0)
      refuse("readVtu", "a VTK XML file", "not with \"<?xml\" or \"<VTKFile\"");
  } else if (format == "vtk") {
    if (other != "a VTK legacy file")
      refuse("readVtk", "a VTK legacy file", "not with \"# vtk DataFile Version\"");
  } else if (format == "exodus") {
    if (other.find("netCDF") == std::string::npos && other.find("HDF5") == std::string::npos)
      refuse("readExodus", "an Exodus II file", "not with the netCDF (\"CDF\") or HDF5 signature");
  } else if (format == "plot3d" || format == "inp") {
    if (!other.empty() && other.rfind("an XML", 0) != 0)
      refuse(format == "inp" ? "readInp" : "readPlot3d",
             format == "inp" ? "an AVS UCD file" : "a PLOT3D grid", "not like the format's data");
  }
}

// Counts in a header that the file cannot hold: VTK would allocate them (terabytes, or
// gigabytes it then spends minutes filling) before noticing. Legacy files: every count
// on a POINTS, CELLS, CELL_TYPES, POINT_DATA, CELL_DATA or DIMENSIONS line is a number
// of stored values (or, for DIMENSIONS, of points that need a value each), each at least
// a byte. XML files: NumberOfPoints and NumberOfCells, allowing zlib's best ratio
// (~1032:1) when the file is compressed.
void checkHeaderCounts(const std::string& path, const std::string& format) {
  std::error_code ec;
  const auto size = static_cast<double>(std::filesystem::file_size(path, ec));
  if (ec) return;
  std::ifstream in(path, std::ios::binary);
  std::string head(std::size_t(std::min<double>(size, 1 << 20)), '\0');
  in.read(head.data(), std::streamsize(head.size()));
  auto refuse = [&](const std::string& what, double values, double room) {
    std::ostringstream os;
    os.precision(15);
    os << "readMesh: " << path << ": " << what << " asks for " << values << " values, but the file ("
       << withCommas(std::size_t(size)) << " bytes) can hold at most " << room
       << ": a corrupt or hostile header";
    throw Error(os.str());
  };
  if (format == "vtk") {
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
        if (3 * a > size) refuse(at, 3 * a, size);
      } else if (key == "CELLS" && (ls >> a >> b)) {
        if (b > size || a > size) refuse(at, std::max(a, b), size);
      } else if ((key == "CELL_TYPES" || key == "POINT_DATA" || key == "CELL_DATA") && (ls >> a)) {
        if (a > size) refuse(at, a, size);
      } else if (key == "DIMENSIONS" && (ls >> a >> b >> c)) {
        if (a * b * c > size) refuse(at, a * b * c, size);
      }
    }
  } else if (format == "vtu") {
    const bool compressed = head.find("compressor=") != std::string::npos;
    const double room = compressed ? size * 1100.0 : size;
    for (const char* attr : {"NumberOfPoints=\"", "NumberOfCells=\""}) {
      for (std::size_t at = head.find(attr); at != std::string::npos; at = head.find(attr, at + 1)) {
        const double n = std::atof(head.c_str() + at + std::strlen(attr));
        const double values = attr[8] == 'P' ? 3 * n : n;
        if (values > room) {
          const std::size_t from = at + std::strlen(attr);
          const std::string number = head.substr(from, head.find('"', from) - from);
          refuse(std::string(attr, std::strlen(attr) - 2) + "=\"" + printable(number, 24) + "\"", values, room);
        }
      }
    }
  }
}

}  // namespace

TetMesh readWithVtk(const std::string& path, const std::string& format, const ReadOptions& options) {
  checkMagic(path, format);
  checkHeaderCounts(path, format);
  TetMesh mesh;
  if (format == "vtu") mesh = readVtu(path, options);
  else if (format == "vtk") mesh = readLegacyVtk(path, options);
  else if (format == "inp") mesh = readAvsUcd(path, options);
  else if (format == "plot3d") mesh = readPlot3d(path, options);
  else if (format == "exodus") mesh = readExodus(path, options);
  else throw Error("readMesh: " + path + ": internal: no VTK reader for format '" + format + "'");
  finishMesh(mesh, options, "readMesh");
  return mesh;
}

}  // namespace ptvr::io
