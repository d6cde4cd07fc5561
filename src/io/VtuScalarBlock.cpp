#include "io/VtuScalarBlock.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>

#include <zlib.h>

#include "io/PvdScanner.h"

namespace ptvr::io {
namespace {

// One word of a block header, as the file's header_type says.
std::uint64_t headerWord(const std::string& bytes, std::size_t at, bool header64) {
  if (header64) {
    std::uint64_t v;
    std::memcpy(&v, bytes.data() + at, 8);
    return v;
  }
  std::uint32_t v;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

}  // namespace

std::optional<std::string> readFileBytes(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return std::nullopt;
  std::string bytes;
  char buf[1 << 16];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) bytes.append(buf, n);
  std::fclose(f);
  return bytes;
}

std::optional<VtuLayout> parseVtuLayout(const std::string& bytes) {
  const std::size_t appended = bytes.find("<AppendedData");
  if (appended == std::string::npos) return std::nullopt;
  const std::size_t underscore = bytes.find('_', appended);
  if (underscore == std::string::npos) return std::nullopt;
  const std::size_t data = underscore + 1;
  const std::string header = bytes.substr(0, underscore);
  VtuLayout layout;
  try {
    PvdScanner scan(header, "vtu");
    XmlTag tag;
    std::string section;
    int pieces = 0;
    bool raw = false;
    while (scan.next(tag)) {
      if (tag.closing) continue;
      auto attr = [&](const char* k) {
        const auto it = tag.attributes.find(k);
        return it == tag.attributes.end() ? std::string() : it->second;
      };
      if (tag.name == "VTKFile") {
        if (attr("type") != "UnstructuredGrid" || attr("byte_order") != "LittleEndian") return std::nullopt;
        const std::string ht = attr("header_type"), comp = attr("compressor");
        if (!ht.empty() && ht != "UInt32" && ht != "UInt64") return std::nullopt;
        if (!comp.empty() && comp != "vtkZLibDataCompressor") return std::nullopt;
        layout.header64 = ht == "UInt64";
        layout.zlib = !comp.empty();
      } else if (tag.name == "Piece") {
        if (++pieces > 1) return std::nullopt;
        layout.points = std::stoull(attr("NumberOfPoints"));
        layout.cells = std::stoull(attr("NumberOfCells"));
      } else if (tag.name == "PointData" || tag.name == "CellData" || tag.name == "Points" || tag.name == "Cells") {
        section = tag.name;
      } else if (tag.name == "DataArray") {
        if (attr("format") != "appended") return std::nullopt;
        VtuBlock b;
        b.section = section;
        b.name = attr("Name");
        b.type = attr("type");
        if (!attr("NumberOfComponents").empty()) b.components = std::stoi(attr("NumberOfComponents"));
        b.begin = data + std::stoull(attr("offset"));
        layout.blocks.push_back(b);
      } else if (tag.name == "AppendedData") {
        raw = attr("encoding") == "raw";
      }
    }
    if (pieces != 1 || !raw) return std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
  const std::size_t word = layout.header64 ? 8 : 4;
  for (auto& b : layout.blocks) {
    if (b.begin + 3 * word > bytes.size()) return std::nullopt;
    std::uint64_t size = 0;
    if (layout.zlib) {
      const std::uint64_t n = headerWord(bytes, b.begin, layout.header64);
      if (n > (bytes.size() - b.begin) / word) return std::nullopt;
      size = (3 + n) * word;
      if (b.begin + size > bytes.size()) return std::nullopt;
      for (std::uint64_t i = 0; i < n; ++i) size += headerWord(bytes, b.begin + (3 + i) * word, layout.header64);
    } else {
      size = word + headerWord(bytes, b.begin, layout.header64);
    }
    if (size > bytes.size() - b.begin) return std::nullopt;
    b.end = b.begin + size;
  }
  return layout;
}

std::string storedTopology(const VtuLayout& layout, const std::string& bytes) {
  std::string sig = std::to_string(layout.points) + " " + std::to_string(layout.cells) +
                    (layout.zlib ? " zlib" : " raw") + (layout.header64 ? " 64\n" : " 32\n");
  for (const auto& b : layout.blocks)
    if (b.section == "Points" || b.section == "Cells") {
      sig += b.section + " " + b.name + " " + b.type + " " + std::to_string(b.components) + "\n";
      sig.append(bytes, b.begin, b.end - b.begin);
    }
  return sig;
}

std::optional<std::vector<float>> decodeScalars(const VtuLayout& layout, const VtuBlock& b, const std::string& bytes) {
  const bool f32 = b.type == "Float32";
  if ((!f32 && b.type != "Float64") || b.components != 1) return std::nullopt;
  const std::size_t word = layout.header64 ? 8 : 4;
  std::string raw;
  if (layout.zlib) {
    const std::uint64_t n = headerWord(bytes, b.begin, layout.header64);
    const std::uint64_t blockSize = headerWord(bytes, b.begin + word, layout.header64);
    const std::uint64_t lastSize = headerWord(bytes, b.begin + 2 * word, layout.header64);
    const std::uint64_t total = n == 0 ? 0 : (n - 1) * blockSize + (lastSize ? lastSize : blockSize);
    if (total > std::uint64_t(1) << 34) return std::nullopt;
    raw.resize(total);
    std::size_t in = b.begin + (3 + n) * word, out = 0;
    for (std::uint64_t i = 0; i < n; ++i) {
      const std::uint64_t csize = headerWord(bytes, b.begin + (3 + i) * word, layout.header64);
      uLongf len = uLongf(i + 1 == n && lastSize ? lastSize : blockSize);
      if (uncompress(reinterpret_cast<Bytef*>(raw.data() + out), &len,
                     reinterpret_cast<const Bytef*>(bytes.data() + in), uLong(csize)) != Z_OK)
        return std::nullopt;
      out += len;
      in += csize;
    }
    if (out != total) return std::nullopt;
  } else {
    raw.assign(bytes, b.begin + word, b.end - b.begin - word);
  }
  const std::size_t size = f32 ? 4 : 8;
  if (raw.size() != layout.points * size) return std::nullopt;
  std::vector<float> v(layout.points);
  if (f32) {
    std::memcpy(v.data(), raw.data(), raw.size());
  } else {
    for (std::size_t i = 0; i < v.size(); ++i) {
      double d;
      std::memcpy(&d, raw.data() + 8 * i, 8);
      v[i] = float(d);
    }
  }
  return v;
}

}  // namespace ptvr::io
