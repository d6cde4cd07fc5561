#include "io/VtuAppendedData.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>

#include <zlib.h>

#include "io/PvdScanner.h"

namespace ptvr::io {
namespace {

// One word of a block header, as the file's header_type says.
std::uint64_t headerWord(std::string_view bytes, std::size_t at, bool header64) {
  if (header64) {
    std::uint64_t v;
    std::memcpy(&v, bytes.data() + at, 8);
    return v;
  }
  std::uint32_t v;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

std::optional<VtuLayout> decline(std::string* why, std::string reason) {
  if (why) *why = std::move(reason);
  return std::nullopt;
}

// The attributes of the XML header into `layout`; false (with `why`) for what the
// decoder does not handle.
bool readHeader(const std::string& header, std::size_t data, VtuLayout& layout, std::string* why) {
  PvdScanner scan(header, "vtu");
  XmlTag tag;
  std::string section;
  int pieces = 0;
  bool raw = false;
  auto no = [&](std::string reason) {
    decline(why, std::move(reason));
    return false;
  };
  while (scan.next(tag)) {
    if (tag.closing) continue;
    auto attr = [&](const char* k) {
      const auto it = tag.attributes.find(k);
      return it == tag.attributes.end() ? std::string() : it->second;
    };
    if (tag.name == "VTKFile") {
      if (attr("type") != "UnstructuredGrid") return no("type=\"" + attr("type") + "\"");
      if (attr("byte_order") != "LittleEndian") return no("byte_order=\"" + attr("byte_order") + "\"");
      const std::string ht = attr("header_type"), comp = attr("compressor");
      if (!ht.empty() && ht != "UInt32" && ht != "UInt64") return no("header_type=\"" + ht + "\"");
      if (!comp.empty() && comp != "vtkZLibDataCompressor") return no("compressor=\"" + comp + "\"");
      layout.header64 = ht == "UInt64";
      layout.zlib = !comp.empty();
    } else if (tag.name == "Piece") {
      if (++pieces > 1) return no("more than one piece");
      layout.points = std::stoull(attr("NumberOfPoints"));
      layout.cells = std::stoull(attr("NumberOfCells"));
    } else if (tag.name == "PointData" || tag.name == "CellData" || tag.name == "Points" ||
               tag.name == "Cells") {
      section = tag.name;
    } else if (tag.name == "DataArray" || tag.name == "Array") {  // Array: strings
      if (attr("format") != "appended") return no("inline " + attr("format") + " data");
      VtuBlock b;
      b.section = section;
      b.name = attr("Name");
      b.type = attr("type");
      if (!attr("NumberOfComponents").empty()) b.components = std::stoi(attr("NumberOfComponents"));
      b.begin = data + std::stoull(attr("offset"));
      layout.blocks.push_back(b);
    } else if (tag.name == "AppendedData") {
      raw = attr("encoding") == "raw";
      if (!raw) return no("appended data encoded as " + attr("encoding"));
    }
  }
  if (pieces != 1) return no("no piece");
  if (!raw) return no("no raw appended data");
  return true;
}

}  // namespace

std::optional<std::string> readFileBytes(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return std::nullopt;
  std::string bytes;
  if (std::fseek(f, 0, SEEK_END) == 0) {
    const long size = std::ftell(f);
    if (size > 0) bytes.reserve(std::size_t(size));
    std::rewind(f);
  }
  char buf[1 << 16];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) bytes.append(buf, n);
  std::fclose(f);
  return bytes;
}

std::optional<VtuLayout> parseVtuLayout(std::string_view bytes, std::string* why) {
  const std::size_t appended = bytes.find("<AppendedData");
  if (appended == std::string::npos) {
    for (const char* format : {"ascii", "binary"})
      if (bytes.find(std::string("format=\"") + format + "\"") != std::string::npos)
        return decline(why, std::string("inline ") + format + " data");
    return decline(why, "no appended data");
  }
  const std::size_t underscore = bytes.find('_', appended);
  if (underscore == std::string::npos) return decline(why, "no '_' starting the appended data");
  const std::size_t data = underscore + 1;
  const std::string header(bytes.substr(0, underscore));
  VtuLayout layout;
  try {
    if (!readHeader(header, data, layout, why)) return std::nullopt;
  } catch (const std::exception&) {
    return decline(why, "an XML header the decoder does not parse");
  }
  const std::size_t word = layout.header64 ? 8 : 4;
  for (auto& b : layout.blocks) {
    if (b.begin + 3 * word > bytes.size()) return decline(why, "a block past the end of the file");
    std::uint64_t size = 0;
    if (layout.zlib) {
      const std::uint64_t n = headerWord(bytes, b.begin, layout.header64);
      if (n > (bytes.size() - b.begin) / word) return decline(why, "a block header past the end of the file");
      size = (3 + n) * word;
      if (b.begin + size > bytes.size()) return decline(why, "a block header past the end of the file");
      for (std::uint64_t i = 0; i < n; ++i) size += headerWord(bytes, b.begin + (3 + i) * word, layout.header64);
    } else {
      size = word + headerWord(bytes, b.begin, layout.header64);
    }
    if (size > bytes.size() - b.begin) return decline(why, "a block past the end of the file");
    b.end = b.begin + size;
  }
  return layout;
}

std::string storedTopology(const VtuLayout& layout, std::string_view bytes) {
  std::string sig = std::to_string(layout.points) + " " + std::to_string(layout.cells) +
                    (layout.zlib ? " zlib" : " raw") + (layout.header64 ? " 64\n" : " 32\n");
  for (const auto& b : layout.blocks)
    if (b.section == "Points" || b.section == "Cells") {
      sig += b.section + " " + b.name + " " + b.type + " " + std::to_string(b.components) + "\n";
      sig.append(bytes.substr(b.begin, b.end - b.begin));
    }
  return sig;
}

std::optional<DecodedBlock> decodeBlock(const VtuLayout& layout, const VtuBlock& b, std::string_view bytes) {
  const std::size_t word = layout.header64 ? 8 : 4;
  DecodedBlock out;
  if (!layout.zlib) {
    out.data = bytes.substr(b.begin + word, b.end - b.begin - word);
    return out;
  }
  const std::uint64_t n = headerWord(bytes, b.begin, layout.header64);
  const std::uint64_t blockSize = headerWord(bytes, b.begin + word, layout.header64);
  const std::uint64_t lastSize = headerWord(bytes, b.begin + 2 * word, layout.header64);
  if (n > 0 && (blockSize == 0 || lastSize > blockSize)) return std::nullopt;
  const std::uint64_t total = n == 0 ? 0 : (n - 1) * blockSize + (lastSize ? lastSize : blockSize);
  // A hostile header may claim far more than zlib's best ratio (~1032:1) allows.
  if (total > std::uint64_t(1) << 34 || total / 1100 > b.end - b.begin) return std::nullopt;
  out.owned = std::make_unique_for_overwrite<char[]>(std::max<std::uint64_t>(total, 1));
  char* raw = out.owned.get();
  std::vector<std::uint64_t> from(n + 1, b.begin + (3 + n) * word);
  for (std::uint64_t i = 0; i < n; ++i)
    from[i + 1] = from[i] + headerWord(bytes, b.begin + (3 + i) * word, layout.header64);
  std::atomic<bool> ok{true};
  // Each compressed block inflates into its own part of `raw`: independent, so in parallel.
#pragma omp parallel for schedule(dynamic, 4)
  for (std::int64_t i = 0; i < std::int64_t(n); ++i) {
    const bool last = std::uint64_t(i) + 1 == n;
    const uLongf want = uLongf(last && lastSize ? lastSize : blockSize);
    uLongf len = want;
    if (uncompress(reinterpret_cast<Bytef*>(raw + std::uint64_t(i) * blockSize), &len,
                   reinterpret_cast<const Bytef*>(bytes.data() + from[i]), uLong(from[i + 1] - from[i])) != Z_OK ||
        len != want)
      ok = false;
  }
  if (!ok) return std::nullopt;
  out.data = std::string_view(raw, total);
  return out;
}

std::optional<std::vector<float>> decodeScalars(const VtuLayout& layout, const VtuBlock& b, std::string_view bytes) {
  const bool f32 = b.type == "Float32";
  if ((!f32 && b.type != "Float64") || b.components != 1) return std::nullopt;
  const auto block = decodeBlock(layout, b, bytes);
  if (!block) return std::nullopt;
  const std::string_view raw = block->data;
  const std::size_t size = f32 ? 4 : 8;
  if (raw.size() != layout.points * size) return std::nullopt;
  std::vector<float> v(layout.points);
  if (f32) {
    std::memcpy(v.data(), raw.data(), raw.size());
  } else {
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = float(loadValue<double>(raw.data(), i));
  }
  return v;
}

}  // namespace ptvr::io
