#include "io/CellSplit.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellTypes.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkDataSetAttributes.h>
#include <vtkDataSetTriangleFilter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include "core/Error.h"
#include "io/NumberFormat.h"
#include "io/VtkCapture.h"

namespace ptvr::io {
namespace {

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

}  // namespace

bool splittable(int type) {
  return type == VTK_HEXAHEDRON || type == VTK_VOXEL || type == VTK_WEDGE || type == VTK_PYRAMID;
}

std::string countList(const std::map<int, std::size_t>& counts) {
  std::string s;
  for (const auto& [type, n] : counts)
    appendItem(s, withCommas(n) + " " + cellTypeName(type, n));
  return s;
}

// Names the readers invent for bookkeeping, not data.
bool bookkeepingArray(const std::string& name) {
  return name.rfind("vtk", 0) == 0 || name == "GlobalNodeId" || name == "PedigreeNodeId" ||
         name == "ObjectId" || name == "IBlank";
}

bool firstArrayOnly(const ReadOptions& options) {
  return options.firstArrayOnly && options.arrays.empty();
}

bool wanted(const std::string& name, const std::string& base, const ReadOptions& options) {
  if (options.arrays.empty()) return true;
  for (const auto& a : options.arrays)
    if (a == name || a == base) return true;
  return false;
}

namespace {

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

// Cell types: refuse what cannot be made of tetrahedra, naming a first offender.
void countCellTypes(vtkDataSet* ds, const std::string& path, Piece& piece) {
  std::map<int, std::size_t> refused;
  vtkIdType firstRefused = -1;
  for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c) {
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
}

// The positions in double; returns the vertices with a non-finite coordinate (only
// with --sanitize: without, the first is an Error).
std::vector<vtkIdType> readPoints(vtkDataSet* ds, const std::string& path, const ReadOptions& options,
                                  Piece& piece) {
  const vtkIdType np = ds->GetNumberOfPoints();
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
  return nonFinite;
}

// The split itself (see the header), into piece.tets, with the counts for the notes.
void splitCells(vtkDataSet* ds, const std::string& path, const std::vector<vtkIdType>& nonFinite,
                VtkCapture& capture, Piece& piece) {
  const vtkIdType np = ds->GetNumberOfPoints();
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
}

// Blanking: only iblank 0 hides a point. VTK's PLOT3D reader turns a hidden point
// into hidden cells (the split skips them); the point itself may or may not carry
// HIDDENPOINT. Drop the cells that use a hidden point, then every point of a blanked
// grid that no kept cell uses (only blanking makes a structured point unused).
void dropBlanked(vtkDataSet* ds, Piece& piece) {
  const vtkIdType np = ds->GetNumberOfPoints();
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
}

}  // namespace

Piece convertDataSet(vtkDataSet* ds, const std::string& path, const ReadOptions& options,
                     VtkCapture& capture) {
  Piece piece;
  auto* grid = vtkUnstructuredGrid::SafeDownCast(ds);
  piece.structured = grid == nullptr;
  if (grid && grid->GetCells() == nullptr)
    throw Error("readMesh: " + path + ": the grid has no cell array");
  countCellTypes(ds, path, piece);
  const std::vector<vtkIdType> nonFinite = readPoints(ds, path, options, piece);
  convertArrays(ds, options, piece);

  const bool needsSplit = piece.structured || std::any_of(piece.cellTypes.begin(),
      piece.cellTypes.end(), [](const auto& tc) { return splittable(tc.first); });
  if (!needsSplit) {
    if (grid) copyTets(grid, path, piece.tets);
    return piece;
  }
  if (grid) checkIndices(grid, path);
  splitCells(ds, path, nonFinite, capture, piece);
  dropBlanked(ds, piece);
  return piece;
}

}  // namespace ptvr::io
