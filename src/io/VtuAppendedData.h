#pragma once
// The appended data of a .vtu, decoded without VTK: the layout of its blocks and the
// bytes of one block. Two readers use it: the .vtu reader's fast path (io/VtuAppendedReader.h,
// a whole mesh) and a time series' scalar fast path (io/Series.h: when a step's Points
// and Cells blocks are stored byte for byte as the base step's, only its scalar block is
// decoded). Handled: one piece of appended raw little-endian data (what VTK's and
// ParaView's writers write by default, and writeVtu), zlib-compressed or not, UInt32 or
// UInt64 headers. Anything else is declined with the reason, and the caller reads the
// file through VTK. Internal to ptvr_io.
//
// Layout: the XML header says where each DataArray's block starts after the '_' of
// <AppendedData>; a block is a header (compressed: block count, block size, last block
// size, compressed sizes; raw: byte count) and the data.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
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
// little-endian data whose blocks lie inside the file. `why` (when given) gets the
// reason in words, e.g. "inline ascii data (format=\"ascii\")".
std::optional<VtuLayout> parseVtuLayout(std::string_view bytes, std::string* why = nullptr);

// What identifies the topology as stored: the counts and the Points and Cells blocks.
// Two files with equal strings hold the same mesh.
std::string storedTopology(const VtuLayout& layout, std::string_view bytes);

// The data bytes of one block: a view into `bytes` when stored raw, else inflated into
// memory of its own (the zlib blocks of an array in parallel).
struct DecodedBlock {
  std::string_view data;
  std::unique_ptr<char[]> owned;  // behind `data` when the block was compressed
};
// nullopt when the block does not decode (a zlib error, sizes that do not add up).
std::optional<DecodedBlock> decodeBlock(const VtuLayout& layout, const VtuBlock& b, std::string_view bytes);

// Calls f(T{}) with T the C++ type of a DataArray type ("Float32" float, "Int64"
// std::int64_t, "UInt8" std::uint8_t, ...); false for a type not handled (String, Bit).
template <class F>
bool withValueType(const std::string& t, F&& f) {
  if (t == "Float32") f(float{});
  else if (t == "Float64") f(double{});
  else if (t == "Int64") f(std::int64_t{});
  else if (t == "Int32") f(std::int32_t{});
  else if (t == "UInt64") f(std::uint64_t{});
  else if (t == "UInt32") f(std::uint32_t{});
  else if (t == "Int16") f(std::int16_t{});
  else if (t == "UInt16") f(std::uint16_t{});
  else if (t == "Int8") f(std::int8_t{});
  else if (t == "UInt8") f(std::uint8_t{});
  else return false;
  return true;
}
// Value i of decoded data of type T (no alignment assumed).
template <class T>
T loadValue(const char* data, std::size_t i) {
  T v;
  std::memcpy(&v, data + i * sizeof(T), sizeof(T));
  return v;
}

// The values of one single-component Float32 or Float64 block as float; nullopt for
// another type, component count or encoding, and for a block that does not decode to
// one value per point.
std::optional<std::vector<float>> decodeScalars(const VtuLayout& layout, const VtuBlock& b, std::string_view bytes);

}  // namespace ptvr::io
