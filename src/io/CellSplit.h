#pragma once
// One VTK data set as tetrahedra (a Piece): which cell types are accepted, the conforming
// split of hexahedra, voxels, wedges and pyramids into tetrahedra, iblank blanking, and
// the point arrays as float. io/MeshAssembly.h joins pieces into a TetMesh. Internal to
// ptvr_io; VTK types appear only declared, so VTK-free readers may include this.
//
// The split: structured grids go through vtkDataSetTriangleFilter's alternating 5-tet
// split (the parity of i+j+k decides, so neighbours agree on their shared face
// diagonals); unstructured cells through vtkOrderedTriangulator, which orders the points
// by global id, so two cells sharing a quad triangulate it the same way.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/TetMesh.h"
#include "io/MeshReader.h"

class vtkDataSet;

namespace ptvr::io {

class VtkCapture;

struct Piece {
  std::vector<glm::dvec3> world;
  std::vector<Tet> tets;
  std::vector<PointArray> arrays;
  std::map<int, std::size_t> cellTypes;  // VTK cell type -> count, as in the file
  std::size_t splitCells = 0, splitTets = 0;
  std::size_t blankedPoints = 0, blankedCells = 0;
  bool structured = false;
};

// The data set as tetrahedra, with its point arrays (as ReadOptions::arrays and
// firstArrayOnly select them). Throws Error naming the file for cell types that cannot
// be made of tetrahedra (with counts and a first offending cell), vertex ids out of
// range, and, without --sanitize, a vertex with a non-finite coordinate (with it, the
// vertex stays NaN for finishMesh() to drop).
Piece convertDataSet(vtkDataSet* ds, const std::string& path, const ReadOptions& options, VtkCapture& capture);

// Whether the split makes tetrahedra of this VTK cell type (hexahedron, voxel, wedge,
// pyramid).
bool splittable(int type);
// "37,479 hexahedra, 12 wedges": counts per VTK cell type, for notes and errors.
std::string countList(const std::map<int, std::size_t>& counts);
// Names the readers invent for bookkeeping, not data (vtk*, GlobalNodeId, IBlank, ...).
bool bookkeepingArray(const std::string& name);
// ReadOptions::firstArrayOnly in effect: no array named, only the first one wanted.
bool firstArrayOnly(const ReadOptions& options);
// Whether ReadOptions::arrays asks for `name`, or for `base`, the vector it is a
// component of (all are wanted when it is empty).
bool wanted(const std::string& name, const std::string& base, const ReadOptions& options);

}  // namespace ptvr::io
