#pragma once
// Reader for ASCII AVS UCD (.inp), written here because VTK 9.1's vtkAVSucdReader
// misreads node-data labels without units ("density," as in SPX): it takes the
// newline into the array name, sets the stream's failbit, leaves the values
// uninitialised and can crash. This one reads coordinates in double, maps arbitrary
// node ids, reorders pyramids (AVS apex first, VTK apex last), reads node data
// (scalars and vectors, "label, units" with units optional), and skips cell and model
// data. Errors name the file and the line. Binary UCD still goes through VTK.
#include <string>

#include "core/TetMesh.h"
#include "io/MeshReader.h"

namespace ptvr::io {

// The "inp" row of io/MeshFormats.cpp: binary UCD (first byte 7) through VTK
// (io/AvsUcdBinaryReader.h), ASCII through readAvsUcdAscii(). The caller (readMesh) runs
// finishMesh().
TetMesh readAvsUcd(const std::string& path, const ReadOptions& options);
// Reads an ASCII file.
TetMesh readAvsUcdAscii(const std::string& path, const ReadOptions& options);
// Parses ASCII UCD text (`path` names it in messages), without finishMesh(): for
// readAvsUcdAscii() and the fuzz target. Counts are checked against the text's size
// before anything is allocated for them.
TetMesh parseAvsUcdAsciiText(std::string text, const std::string& path, const ReadOptions& options);

}  // namespace ptvr::io
