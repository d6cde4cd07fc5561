#pragma once
// VTK XML unstructured grids (.vtu), through vtkXMLUnstructuredGridReader: one or more
// pieces, any encoding VTK reads. With firstArrayOnly only the first array is decoded
// (VTK's array selection). Internal to ptvr_io: the "vtu" row of io/MeshFormats.cpp.
#include <string>

#include "core/TetMesh.h"
#include "io/MeshReader.h"

namespace ptvr::io {

// Reads the file, without finishMesh() (readMesh runs it).
TetMesh readVtu(const std::string& path, const ReadOptions& options);

// NumberOfPoints and NumberOfCells against the file's size, allowing zlib's best ratio
// (~1032:1) when the file is compressed.
void checkVtuHeader(const std::string& path, double size, const std::string& head);

}  // namespace ptvr::io
