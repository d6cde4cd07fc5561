#pragma once
// What readMesh() does to every mesh after its reader: the checks common to all formats,
// and --sanitize (ReadOptions::sanitize). Internal to ptvr_io.
//
// Without --sanitize:
//   errors   a vertex with a non-finite coordinate or a non-finite value in a loaded
//            point array (named by vertex), a mesh with no vertices or no cells; then
//            TetMesh::validate().
//   warnings (readerNotes "warning: ...", shown by `ptvr info`) for quirks that render:
//            cells that repeat a vertex (zero volume, drawn as nothing), faces shared by
//            more than two cells, vertices at the same position as another, vertices no
//            cell uses. Each names the first offender.
// With --sanitize (each step counted in a readerNotes "sanitize: ..." line):
//   1. vertices with a non-finite coordinate or value: every cell using one is dropped.
//      The value is not replaced (by 0 or a neighbour's): an invented value would be
//      coloured by the transfer function as if it were data, and 0 can lie outside the
//      data range and stretch a preset fitted to it. A dropped cell leaves a visible
//      hole where the data is missing, which is what the file says (ParaView, too,
//      treats NaN as "no value").
//   2. coincident vertices (same position and the same value in every loaded array) are
//      merged into the first; coincident vertices whose values differ are kept (a
//      discontinuity, not a duplicate) and counted.
//   3. cells that repeat a vertex (also those the merge made) are dropped.
//   4. cells with the same four vertices as an earlier cell are dropped.
//   5. vertices no cell uses are removed.
//   Faces still shared by more than two cells stay a warning: which cell is wrong
//   cannot be told from the file. Nothing left after the steps is an Error.
// Indices out of range and counts that disagree with the data stay errors with
// --sanitize: they mean the file is misread (1-based indices, a wrong header), and
// dropping what does not fit would hide that.
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "core/TetMesh.h"
#include "io/MeshReader.h"

namespace ptvr::io {

// Sets mesh positions from world coordinates like TetMesh::setWorldPositions, but a
// vertex with a non-finite coordinate keeps NaN in `positions` (the origin and bounds
// come from the finite ones) so that finishMesh() can drop it under --sanitize.
void setWorldPositionsKeepingNonFinite(TetMesh& mesh, std::vector<glm::dvec3> world);

// The checks above, then TetMesh::validate(). `function` starts every message
// ("readMesh").
void finishMesh(TetMesh& mesh, const ReadOptions& options, const std::string& function = "readMesh");

// Merges vertices at the same position with the same value in every array into the
// first (the copies of a boundary point that pieces of a decomposed mesh each hold),
// drops the cells that then repeat a vertex and the vertices no cell uses; returns the
// vertices merged. What --sanitize's step 2 does, for readers that join pieces (.pvtu).
std::size_t weldCoincidentVertices(TetMesh& mesh);

// Before reading a format without time steps: --time-step other than 0 is an Error
// naming the file.
void noTimeSteps(const std::string& path, const ReadOptions& options);

// The first bytes of a file (`head`, 32 are enough) identify a well-known format (PNG,
// JPEG, gzip, zip, PDF, HDF5, netCDF, OpenEXR, TIFF, VTK XML, VTK legacy): its name,
// e.g. "a PNG image", else "".
std::string sniffFormat(std::string_view head);
// The same for the first bytes of the file at `path` ("" when it cannot be read).
std::string sniffFile(const std::string& path);

}  // namespace ptvr::io
