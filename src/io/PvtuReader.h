#pragma once
// VTK XML parallel unstructured grids (.pvtu): a header naming piece files (.vtu), as a
// simulation's domain decomposition writes them, every piece with its own copy of the
// points on its boundary. Read through VTK's vtkXMLPUnstructuredGridReader (all pieces,
// in order), joined, and the copies of each boundary point welded into one (same position
// and the same values), so the pieces' cells share faces again; readerNotes say how many
// pieces and welds. A piece that is missing or cannot be read is an Error naming it.
// Internal to ptvr_io.
#include <functional>
#include <string>
#include <vector>

#include "core/Bounds.h"
#include "core/TetMesh.h"
#include "io/MeshReader.h"

namespace ptvr::io {

TetMesh readPvtu(const std::string& path, const ReadOptions& options);

// The piece files a .pvtu names, relative to it, checked to exist (an Error names a
// missing one).
std::vector<std::string> pvtuPieces(const std::string& path);

// Some pieces only (an MPI rank's share, mpi/Redistribute.h): the .vtu files `files`
// read with VTK, joined and welded, positions offsets from the origin `chooseOrigin`
// returns for the joined points' world bounds (ranks agree on one there, so that a point
// two pieces share has the same float offsets on every rank), and the vertices numbered
// in the order of their positions (then values): an order every rank sees the same, so
// that clipping at a plane makes the same new vertices and quad diagonals where two
// ranks' cells share a face. No files: an empty mesh (chooseOrigin is still called, with
// empty bounds).
TetMesh readPiecesInOrder(const std::vector<std::string>& files, const ReadOptions& options,
                          const std::function<glm::dvec3(const Bounds&)>& chooseOrigin);

}  // namespace ptvr::io
