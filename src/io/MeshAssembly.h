#pragma once
// Pieces (io/CellSplit.h) -> TetMesh, and what every VTK-based reader does around it:
// the pieces of a (composite) data set, joined (PLOT3D blocks, Exodus element blocks)
// with the readerNotes "format: ...", "cells in file: ...", the split and iblank counts;
// requested arrays that no reader produced; the first-array-only note; VTK's warnings.
// Also the way in for a reader of our own that builds VTK-style cells (AVS UCD):
// meshFromCells(). Internal to ptvr_io; VTK types appear only declared.
#include <cstdint>
#include <string>
#include <vector>

#include "core/TetMesh.h"
#include "io/CellSplit.h"
#include "io/MeshReader.h"

class vtkDataObject;

namespace ptvr::io {

class VtkCapture;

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

// The data sets of `data` (every leaf of a composite that holds points) as pieces;
// Error when there is none.
std::vector<Piece> leaves(vtkDataObject* data, const std::string& path, const ReadOptions& options,
                          VtkCapture& capture);
// Joins pieces into one mesh with its readerNotes; `label` names the format ("format:
// ..."). `sharedPoints`: every piece holds the same point list (Exodus without point
// squeezing), so only cells append. Error when no points or no cells are left.
TetMesh assemble(std::vector<Piece>& pieces, const std::string& path, const std::string& label,
                 bool sharedPoints);

// Names of the point arrays a VTK data set offers, before any selection.
std::vector<std::string> pointArrayNames(vtkDataObject* data);
// Requested arrays (ReadOptions::arrays) that no reader produced: an Error listing
// `available`, what the file has.
void checkRequestedArrays(const TetMesh& mesh, const ReadOptions& options,
                          const std::vector<std::string>& available);

// With firstArrayOnly (io/CellSplit.h) in effect and more than one point array in the
// file (`inFile`, its names; reader bookkeeping arrays do not count), the readerNotes
// line "point arrays loaded: 1 of N ('name', the first; --array picks another)" followed
// by `how` (why the others were still read, or "").
void noteFirstArrayOnly(TetMesh& mesh, const ReadOptions& options,
                        const std::vector<std::string>& inFile, const std::string& how);

// The first five distinct VTK warnings of the read as readerNotes "VTK warning: ...".
void addWarnings(const VtkCapture& capture, TetMesh& mesh);

}  // namespace ptvr::io
