#pragma once
// Binary AVS UCD (.inp starting with the byte 7), through vtkAVSucdReader, which reads
// every array (the others are dropped after reading with firstArrayOnly). ASCII UCD has
// a reader of our own (io/AvsUcdReader.h), which also picks between the two. Internal to
// ptvr_io.
#include <string>

#include "core/TetMesh.h"
#include "io/MeshReader.h"

namespace ptvr::io {

// Reads the file, without finishMesh() (readMesh runs it).
TetMesh readAvsUcdBinary(const std::string& path, const ReadOptions& options);

}  // namespace ptvr::io
