#pragma once
// The .vtu reader's fast path: a whole mesh decoded from appended data without VTK
// (io/VtuAppendedData.h: one piece of appended raw little-endian data, zlib-compressed
// or not, the layout VTK's and ParaView's writers use by default), when every cell is a
// tetrahedron. The mesh is the one the VTK path (io/VtuReader.h) reads, bit for bit:
// the same positions, cells, arrays (selected as ReadOptions says, vectors as magnitude
// plus components, every value through double to float as VTK's GetComponent gives it)
// and reader notes.
//
// Anything else is declined with the reason, and readVtu reads the file through VTK:
// other encodings and layouts (ascii, inline binary, base64, big-endian, lz4/lzma, more
// than one piece), cells that are not tetrahedra (VTK splits or refuses them), string
// arrays where they matter, and every data error (an index out of range, a non-finite
// coordinate, a block that does not decode or holds the wrong count), so that a bad file
// gets the VTK path's own error message. Internal to ptvr_io.
#include <optional>
#include <string>
#include <string_view>

#include "core/TetMesh.h"
#include "io/MeshReader.h"

namespace ptvr::io {

struct VtuFastRead {
  std::optional<TetMesh> mesh;  // without finishMesh() (readMesh runs it)
  std::string declined;         // why not, when !mesh: "inline ascii data", ...
};

// `bytes`: the whole file; `path` names it in notes.
VtuFastRead readVtuAppended(std::string_view bytes, const std::string& path, const ReadOptions& options);

}  // namespace ptvr::io
