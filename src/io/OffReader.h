#pragma once
// Reader for the tetrahedral ".off" format of the projected-tetrahedra literature
// (HAVS and its successors), written without VTK:
//   nverts ntets
//   x y z s        (nverts lines: position and one scalar)
//   i j k l        (ntets lines: 0-based vertex indices)
// Blank lines and lines starting with '#' are skipped. The scalar becomes the point
// array "scalar". Errors name the file and the line.
#include <string>

#include "core/TetMesh.h"
#include "io/MeshReader.h"

namespace ptvr {

// Reads and checks the file like readMesh() (io/InputChecks.h; options.sanitize): the
// "off" row of io/MeshFormats.cpp. The file has no time steps and one array, "scalar".
TetMesh readOff(const std::string& path, const ReadOptions& options = {});

namespace io {
// Parses .off text (`path` names it in messages) without the checks of finishMesh():
// the parser alone, for readOff() and the fuzz target. With options.sanitize non-finite
// numbers are let through (finishMesh drops them); otherwise they fail at their line.
TetMesh parseOffText(std::string text, const std::string& path, const ReadOptions& options = {});
}  // namespace io

}  // namespace ptvr
