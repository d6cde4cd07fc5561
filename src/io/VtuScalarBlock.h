#pragma once
// The fast path of a .vtu time series (io/Series.h): when a step's Points and Cells
// blocks are stored byte for byte as in the base step's file, only its scalar block is
// decoded, here, without VTK. Handled: one piece of appended raw little-endian data
// (what writeVtu and ParaView write), zlib-compressed or not, UInt32 or UInt64 headers,
// Float32 or Float64 scalars. Anything else is nullopt, and the series reads the step
// through readMesh. Internal to ptvr_io.
//
// Layout: the XML header says where each DataArray's block starts after the '_' of
// <AppendedData>; a block is a header (compressed: block count, block size, last block
// size, compressed sizes; raw: byte count) and the data.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ptvr::io {

struct VtuBlock {
  std::string section, name, type;  // section: Points, Cells, PointData or CellData
  int components = 1;
  std::size_t begin = 0, end = 0;  // bytes of the file, header included
};

struct VtuLayout {
  bool zlib = false, header64 = false;
  std::size_t points = 0, cells = 0;
  std::vector<VtuBlock> blocks;
};

// The whole file; nullopt when it cannot be opened.
std::optional<std::string> readFileBytes(const std::string& path);

// The blocks of a .vtu's bytes; nullopt for anything but one piece of appended raw
// little-endian data whose blocks lie inside the file.
std::optional<VtuLayout> parseVtuLayout(const std::string& bytes);

// What identifies the topology as stored: the counts and the Points and Cells blocks.
// Two files with equal strings hold the same mesh.
std::string storedTopology(const VtuLayout& layout, const std::string& bytes);

// The values of one scalar block as float; nullopt for a type, component count or
// encoding not handled, and for a block that does not decode to one value per point.
std::optional<std::vector<float>> decodeScalars(const VtuLayout& layout, const VtuBlock& b, const std::string& bytes);

}  // namespace ptvr::io
