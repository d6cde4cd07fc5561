#pragma once
// VTK legacy data sets (.vtk), through vtkDataSetReader: unstructured, structured and
// rectilinear grids, ASCII or binary. Every attribute is parsed (vtkDataSetReader must, to
// get past it); with firstArrayOnly the others are dropped after reading. Internal to
// ptvr_io: the "vtk" row of io/MeshFormats.cpp.
#include <string>

#include "core/TetMesh.h"
#include "io/MeshReader.h"

namespace ptvr::io {

// Reads the file, without finishMesh() (readMesh runs it).
TetMesh readLegacyVtk(const std::string& path, const ReadOptions& options);

// Every count on a POINTS, CELLS, CELL_TYPES, POINT_DATA, CELL_DATA or DIMENSIONS line is
// a number of stored values (or, for DIMENSIONS, of points that need a value each), each
// at least a byte: more than the file's size is a corrupt or hostile header.
void checkLegacyVtkHeader(const std::string& path, double size, const std::string& head);

}  // namespace ptvr::io
