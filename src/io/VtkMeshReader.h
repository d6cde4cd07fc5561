#pragma once
// The readers that go through VTK (vtu, vtk, inp, plot3d, exodus). Internal to ptvr_io:
// readMesh() dispatches here; no VTK type appears in this header.
#include <cstdint>
#include <string>
#include <vector>

#include "core/TetMesh.h"
#include "io/MeshReader.h"

namespace ptvr::io {

// Cells in VTK's terms, built by a reader of our own (AVS UCD) that wants the same
// cell-type checks and splitting as the VTK readers get.
struct CellSoup {
  std::vector<glm::dvec3> points;
  std::vector<int> types;                // VTK cell type ids (VTK_TETRA, VTK_HEXAHEDRON, ...)
  std::vector<std::int64_t> offsets{0};  // cell c: connectivity[offsets[c] .. offsets[c+1])
  std::vector<std::int64_t> connectivity;  // 0-based point indices, VTK vertex order
  std::vector<PointArray> arrays;
};
// Checks, splits and converts like the VTK readers; `label` names the format for notes.
TetMesh meshFromCells(const CellSoup& cells, const std::string& path, const std::string& label,
                      const ReadOptions& options);

// ReadOptions::firstArrayOnly in effect: no array named, only the first one wanted.
bool firstArrayOnly(const ReadOptions& options);
// With firstArrayOnly in effect and more than one point array in the file (`inFile`, its
// names; reader bookkeeping arrays do not count), the readerNotes line "point arrays
// loaded: 1 of N ('name', the first; --array picks another)" followed by `how` (why the
// others were still read, or "").
void noteFirstArrayOnly(TetMesh& mesh, const ReadOptions& options,
                        const std::vector<std::string>& inFile, const std::string& how);

// `format` is one of vtu|vtk|inp|plot3d|exodus (already resolved by readMesh()).
TetMesh readWithVtk(const std::string& path, const std::string& format, const ReadOptions& options);

}  // namespace ptvr::io
