#pragma once
// VTK XML parallel unstructured grids (.pvtu): a header naming piece files (.vtu), as a
// simulation's domain decomposition writes them, every piece with its own copy of the
// points on its boundary. Read through VTK's vtkXMLPUnstructuredGridReader (all pieces,
// in order), joined, and the copies of each boundary point welded into one (same position
// and the same values), so the pieces' cells share faces again; readerNotes say how many
// pieces and welds. A piece that is missing or cannot be read is an Error naming it.
// Internal to ptvr_io.
#include <string>

#include "core/TetMesh.h"
#include "io/MeshReader.h"

namespace ptvr::io {

TetMesh readPvtu(const std::string& path, const ReadOptions& options);

}  // namespace ptvr::io
