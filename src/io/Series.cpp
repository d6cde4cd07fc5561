#include "io/Series.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <numeric>

#include <zlib.h>

#include "core/Clock.h"
#include "core/Error.h"
#include "core/Glob.h"
#include "core/Hash.h"
#include "core/JoinNames.h"

namespace ptvr {

namespace fs = std::filesystem;

namespace {


// readMesh swaps VTK's global output window while it reads: one read at a time.
TetMesh lockedRead(const std::string& path, const ReadOptions& options) {
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  return readMesh(path, options);
}

// --- .pvd: a tiny XML scanner that tracks lines -----------------------------------------

struct XmlTag {
  std::string name;
  std::map<std::string, std::string> attributes;
  bool closing = false, selfClosing = false;
  int line = 0;
};

class PvdScanner {
public:
  PvdScanner(const std::string& text, const std::string& source) : text_(text), source_(source) {}

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw Error("pvd: " + source_ + ": line " + std::to_string(line) + ": " + what);
  }

  // The next element tag, skipping text, comments, declarations and processing
  // instructions; false at the end of the text.
  bool next(XmlTag& tag) {
    for (;;) {
      const std::size_t lt = text_.find('<', pos_);
      if (lt == std::string::npos) {
        countLines(text_.size());
        return false;
      }
      countLines(lt);
      const int start = line_;
      if (text_.compare(lt, 4, "<!--") == 0) {
        skipTo(lt + 4, "-->", start, "an unterminated comment <!--");
      } else if (text_.compare(lt, 2, "<?") == 0) {
        skipTo(lt + 2, "?>", start, "an unterminated declaration <?");
      } else if (text_.compare(lt, 9, "<![CDATA[") == 0) {
        skipTo(lt + 9, "]]>", start, "an unterminated CDATA section");
      } else if (text_.compare(lt, 2, "<!") == 0) {
        skipTo(lt + 2, ">", start, "an unterminated <! declaration");
      } else {
        parseTag(lt, tag);
        return true;
      }
    }
  }

private:
  void countLines(std::size_t upTo) {
    line_ += int(std::count(text_.begin() + std::ptrdiff_t(pos_), text_.begin() + std::ptrdiff_t(upTo), '\n'));
    pos_ = upTo;
  }
  void skipTo(std::size_t from, const char* end, int start, const char* what) {
    const std::size_t e = text_.find(end, from);
    if (e == std::string::npos) fail(start, what);
    countLines(e + std::strlen(end));
  }
  static bool nameChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == ':';
  }
  void skipSpace(std::size_t& i) {
    while (i < text_.size() && std::isspace(static_cast<unsigned char>(text_[i]))) {
      if (text_[i] == '\n') ++line_;
      ++i;
    }
  }
  std::string decodeEntities(const std::string& v, int line) const {
    std::string out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i] != '&') {
        out += v[i];
        continue;
      }
      const std::size_t semi = v.find(';', i);
      if (semi == std::string::npos) fail(line, "an '&' without ';' in an attribute value");
      const std::string e = v.substr(i + 1, semi - i - 1);
      if (e == "amp") out += '&';
      else if (e == "lt") out += '<';
      else if (e == "gt") out += '>';
      else if (e == "quot") out += '"';
      else if (e == "apos") out += '\'';
      else if (e.size() > 1 && e[0] == '#') {
        char* end = nullptr;
        const long c = e[1] == 'x' ? std::strtol(e.c_str() + 2, &end, 16) : std::strtol(e.c_str() + 1, &end, 10);
        if (*end != '\0' || c <= 0 || c > 127) fail(line, "unsupported character reference '&" + e + ";'");
        out += char(c);
      } else {
        fail(line, "unknown entity '&" + e + ";'");
      }
      i = semi;
    }
    return out;
  }
  void parseTag(std::size_t lt, XmlTag& tag) {
    tag = XmlTag{};
    tag.line = line_;
    std::size_t i = lt + 1;
    if (i < text_.size() && text_[i] == '/') {
      tag.closing = true;
      ++i;
    }
    const std::size_t n0 = i;
    while (i < text_.size() && nameChar(text_[i])) ++i;
    tag.name = text_.substr(n0, i - n0);
    if (tag.name.empty()) fail(tag.line, "'<' not followed by an element name");
    for (;;) {
      skipSpace(i);
      if (i >= text_.size()) fail(tag.line, "element <" + tag.name + "> is not closed with '>'");
      if (text_[i] == '>') {
        ++i;
        break;
      }
      if (text_.compare(i, 2, "/>") == 0) {
        if (tag.closing) fail(line_, "'</" + tag.name + "/>' is not a valid closing tag");
        tag.selfClosing = true;
        i += 2;
        break;
      }
      if (tag.closing) fail(line_, "closing tag </" + tag.name + "> has attributes");
      const std::size_t a0 = i;
      while (i < text_.size() && nameChar(text_[i])) ++i;
      const std::string key = text_.substr(a0, i - a0);
      if (key.empty())
        fail(line_, std::string("unexpected '") + text_[i] + "' in element <" + tag.name + ">");
      const int keyLine = line_;
      skipSpace(i);
      if (i >= text_.size() || text_[i] != '=')
        fail(keyLine, "attribute '" + key + "' of <" + tag.name + "> has no value");
      ++i;
      skipSpace(i);
      if (i >= text_.size() || (text_[i] != '"' && text_[i] != '\''))
        fail(line_, "the value of attribute '" + key + "' of <" + tag.name + "> is not quoted");
      const char quote = text_[i++];
      const std::size_t close = text_.find(quote, i);
      if (close == std::string::npos)
        fail(keyLine, "the value of attribute '" + key + "' of <" + tag.name + "> is not terminated");
      const std::string raw = text_.substr(i, close - i);
      line_ += int(std::count(raw.begin(), raw.end(), '\n'));
      if (tag.attributes.count(key)) fail(keyLine, "attribute '" + key + "' appears twice in <" + tag.name + ">");
      tag.attributes[key] = decodeEntities(raw, keyLine);
      i = close + 1;
    }
    pos_ = i;
  }

  const std::string& text_;
  std::string source_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

// --- .vtu fast path: the scalar block alone ------------------------------------------
// A .vtu with appended raw data (what writeVtu and ParaView write): its XML header says
// where each DataArray's block starts; a block is a header (UInt32 or UInt64 words:
// compressed: block count, block size, last block size, compressed sizes; raw: byte
// count) and the data.

struct VtuBlock {
  std::string section, name, type;
  int components = 1;
  std::size_t begin = 0, end = 0;  // bytes of the file, header included
};

struct VtuLayout {
  bool zlib = false, header64 = false;
  std::size_t points = 0, cells = 0;
  std::vector<VtuBlock> blocks;
};

std::optional<std::string> readFileBytes(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return std::nullopt;
  std::string bytes;
  char buf[1 << 16];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) bytes.append(buf, n);
  std::fclose(f);
  return bytes;
}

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

// nullopt for anything but one piece of appended raw little-endian data.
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

// What identifies the topology as stored: the counts and the Points and Cells blocks.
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

// The values of one scalar block as float; nullopt for a type or encoding not handled.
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

std::string formatTime(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", t);
  return buf;
}

}  // namespace

// --- public helpers ---------------------------------------------------------------------

std::vector<SeriesStep> parsePvd(const std::string& text, const std::string& source) {
  PvdScanner scan(text, source);
  std::vector<XmlTag> stack;
  std::vector<SeriesStep> steps;
  std::map<double, int> timeLines;
  bool sawCollection = false, sawRoot = false;
  XmlTag tag;
  while (scan.next(tag)) {
    if (tag.closing) {
      if (stack.empty()) scan.fail(tag.line, "</" + tag.name + "> closes nothing");
      if (stack.back().name != tag.name)
        scan.fail(tag.line, "</" + tag.name + "> closes <" + stack.back().name + "> of line " +
                                std::to_string(stack.back().line));
      stack.pop_back();
      continue;
    }
    if (stack.empty()) {
      if (sawRoot) scan.fail(tag.line, "a second top-level element <" + tag.name + ">");
      sawRoot = true;
      if (tag.name != "VTKFile")
        scan.fail(tag.line, "the top-level element is <" + tag.name + ">, expected <VTKFile type=\"Collection\">");
      const auto t = tag.attributes.find("type");
      if (t == tag.attributes.end() || t->second != "Collection")
        scan.fail(tag.line, "<VTKFile> has type '" + (t == tag.attributes.end() ? std::string() : t->second) +
                                "', expected 'Collection' (is this a .pvd file?)");
    } else if (tag.name == "Collection") {
      if (stack.back().name != "VTKFile") scan.fail(tag.line, "<Collection> outside <VTKFile>");
      sawCollection = true;
    } else if (tag.name == "DataSet") {
      if (stack.back().name != "Collection") scan.fail(tag.line, "<DataSet> outside <Collection>");
      const auto f = tag.attributes.find("file");
      if (f == tag.attributes.end() || f->second.empty())
        scan.fail(tag.line, "<DataSet> has no 'file' attribute");
      SeriesStep s;
      s.path = f->second;
      s.line = tag.line;
      const auto ts = tag.attributes.find("timestep");
      if (ts == tag.attributes.end()) {
        s.time = double(steps.size());  // ParaView numbers such steps in order too
      } else {
        char* end = nullptr;
        const char* c = ts->second.c_str();
        s.time = std::strtod(c, &end);
        while (end && std::isspace(static_cast<unsigned char>(*end))) ++end;
        if (end == c || *end != '\0' || !std::isfinite(s.time))
          scan.fail(tag.line, "timestep '" + ts->second + "' is not a finite number");
      }
      const auto part = tag.attributes.find("part");
      if (part != tag.attributes.end() && part->second != "0")
        scan.fail(tag.line, "part '" + part->second + "': multi-part collections are not supported");
      const auto [it, fresh] = timeLines.emplace(s.time, s.line);
      if (!fresh)
        scan.fail(tag.line, "timestep " + formatTime(s.time) + " appears twice (also line " +
                                std::to_string(it->second) + "); multi-part collections are not supported");
      if (!steps.empty() && s.time < steps.back().time)
        scan.fail(tag.line, "timestep " + formatTime(s.time) + " comes after " + formatTime(steps.back().time) +
                                "; list the steps in increasing time");
      steps.push_back(std::move(s));
    }
    if (!tag.selfClosing) stack.push_back(tag);
  }
  if (!stack.empty())
    scan.fail(stack.back().line, "<" + stack.back().name + "> is never closed");
  if (!sawRoot) throw Error("pvd: " + source + ": no <VTKFile type=\"Collection\"> element");
  if (!sawCollection) throw Error("pvd: " + source + ": no <Collection> element");
  if (steps.empty()) throw Error("pvd: " + source + ": the collection lists no <DataSet>");
  return steps;
}

bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      std::size_t i1 = i, j1 = j;
      while (i1 < a.size() && digit(a[i1])) ++i1;
      while (j1 < b.size() && digit(b[j1])) ++j1;
      std::size_t za = i, zb = j;  // skip leading zeros, then compare by length and digits
      while (za + 1 < i1 && a[za] == '0') ++za;
      while (zb + 1 < j1 && b[zb] == '0') ++zb;
      if (i1 - za != j1 - zb) return i1 - za < j1 - zb;
      const int c = a.compare(za, i1 - za, b, zb, j1 - zb);
      if (c != 0) return c < 0;
      if (i1 - i != j1 - j) return i1 - i > j1 - j;  // "007" before "7": more zeros first
      i = i1, j = j1;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i, ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

std::string NumberPattern::format(long long index) const {
  char buf[64];
  std::snprintf(buf, sizeof buf, zeroPad ? "%0*lld" : "%*lld", width, index);
  return prefix + buf + suffix;
}

std::optional<NumberPattern> parseNumberPattern(const std::string& text) {
  NumberPattern p;
  std::string* out = &p.prefix;
  bool found = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      *out += text[i];
      continue;
    }
    if (i + 1 < text.size() && text[i + 1] == '%') {
      *out += '%';
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    bool zero = false;
    while (j < text.size() && text[j] == '0') zero = true, ++j;
    int width = 0;
    while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])))
      width = width * 10 + (text[j++] - '0');
    if (j >= text.size() || (text[j] != 'd' && text[j] != 'i' && text[j] != 'u'))
      throw Error("'" + text + "': the pattern may hold one integer conversion (%d, %04d, ...) and %% "
                  "for a literal %; '" + text.substr(i, std::min<std::size_t>(j + 1, text.size()) - i) +
                  "' is none of them");
    if (found) throw Error("'" + text + "': the pattern has more than one integer conversion");
    if (width > 20) throw Error("'" + text + "': field width " + std::to_string(width) + " is too large");
    found = true;
    p.width = width;
    p.zeroPad = zero;
    out = &p.suffix;
    i = j;
  }
  if (!found) return std::nullopt;
  return p;
}

TopologyKey topologyKey(const TetMesh& mesh) {
  TopologyKey k;
  k.vertices = mesh.vertexCount();
  k.cells = mesh.cellCount();
  k.positionHash = fnv1aWords64(&mesh.origin, sizeof mesh.origin);
  k.positionHash = fnv1aWords64(mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3), k.positionHash);
  k.cellHash = fnv1aWords64(mesh.tets.data(), mesh.tets.size() * sizeof(Tet));
  return k;
}

bool sameTopology(const TetMesh& a, const TetMesh& b) {
  return a.vertexCount() == b.vertexCount() && a.cellCount() == b.cellCount() && a.origin == b.origin &&
         std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(glm::vec3)) == 0 &&
         std::memcmp(a.tets.data(), b.tets.data(), a.tets.size() * sizeof(Tet)) == 0;
}

std::size_t StepData::bytes() const {
  std::size_t b = scalars.values.size() * sizeof(float);
  if (mesh)
    b += mesh->positions.size() * sizeof(glm::vec3) + mesh->tets.size() * sizeof(Tet);
  return b;
}

// --- Series -----------------------------------------------------------------------------

std::string Series::kindName() const {
  switch (kind_) {
    case Kind::Collection: return "pvd collection";
    case Kind::Numbered: return "numbered files";
    case Kind::ArrayGlob: return "arrays of one file";
    case Kind::Single: return "one file";
  }
  return "?";
}

std::vector<double> Series::times() const {
  std::vector<double> t;
  for (const auto& s : steps_) t.push_back(s.time);
  return t;
}

namespace {

// The files of a numbered series: index -> path, matched in the pattern's folder.
std::map<long long, std::string> findNumbered(const NumberPattern& pattern, const std::string& spec) {
  const fs::path prefix(pattern.prefix);
  if (pattern.suffix.find('/') != std::string::npos)
    throw Error("Series::open: '" + spec + "': the number must be in the file name, not in a folder name");
  const fs::path dir = prefix.has_parent_path() && pattern.prefix.back() != '/' ? prefix.parent_path()
                       : pattern.prefix.empty() || pattern.prefix.back() != '/' ? fs::path(".")
                                                                                 : prefix;
  const std::string head = pattern.prefix.empty() || pattern.prefix.back() == '/' ? std::string()
                                                                                   : prefix.filename().string();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw Error("Series::open: '" + spec + "': no such folder '" + dir.string() + "'");
  std::map<long long, std::string> found;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= head.size() + pattern.suffix.size()) continue;
    if (name.compare(0, head.size(), head) != 0) continue;
    if (name.compare(name.size() - pattern.suffix.size(), pattern.suffix.size(), pattern.suffix) != 0) continue;
    std::string mid = name.substr(head.size(), name.size() - head.size() - pattern.suffix.size());
    const std::size_t s = mid.find_first_not_of(' ');
    if (s == std::string::npos) continue;
    mid = mid.substr(s);
    if (mid.size() > 18 || !std::all_of(mid.begin(), mid.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    found.emplace(std::stoll(mid), (dir / name).string());
  }
  if (ec) throw Error("Series::open: '" + spec + "': cannot list '" + dir.string() + "': " + ec.message());
  return found;
}

// Steps from the smallest index found to the largest, by the greatest common difference;
// a hole is a step whose file is missing (loadStep reports it).
std::vector<SeriesStep> numberedSteps(const std::map<long long, std::string>& found, const NumberPattern& pattern,
                                      const std::string& array, std::vector<std::string>& notes) {
  long long stride = 0;
  for (auto it = std::next(found.begin()); it != found.end(); ++it)
    stride = std::gcd(stride, it->first - std::prev(it)->first);
  if (stride == 0) stride = 1;
  std::vector<SeriesStep> steps;
  std::vector<long long> holes;
  for (long long i = found.begin()->first; i <= found.rbegin()->first; i += stride) {
    const auto it = found.find(i);
    if (it == found.end()) holes.push_back(i);
    steps.push_back({double(i), it != found.end() ? it->second : pattern.format(i), array, 0});
  }
  if (!holes.empty()) {
    std::string list;
    for (std::size_t h = 0; h < holes.size() && h < 10; ++h) list += (h ? ", " : "") + std::to_string(holes[h]);
    if (holes.size() > 10) list += ", ...";
    notes.push_back(std::to_string(holes.size()) + " missing file(s) in the numbered series " + pattern.prefix +
                    "<n>" + pattern.suffix + ": index " + list);
  }
  return steps;
}

}  // namespace

Series Series::open(const std::string& spec, const SeriesOptions& options) {
  Series s;
  s.spec_ = spec;
  s.options_ = options;
  const std::string ext = fs::path(spec).extension().string();
  std::error_code ec;
  if (hasGlobChars(options.array)) {
    // One file, one array per step.
    if (!fs::is_regular_file(spec, ec)) throw Error("Series::open: " + spec + ": no such file");
    s.kind_ = Kind::ArrayGlob;
    ReadOptions ro = options.read;
    ro.arrays.clear();
    ro.firstArrayOnly = false;  // every array may be a step
    auto whole = std::make_shared<TetMesh>(lockedRead(spec, ro));
    std::vector<std::string> names;
    for (const auto& a : whole->arrays)
      if (globMatch(options.array, a.name)) names.push_back(a.name);
    if (names.empty()) {
      std::vector<std::string> all;
      for (const auto& a : whole->arrays) all.push_back(a.name);
      throw Error("Series::open: " + spec + ": no point array matches '" + options.array +
                  "'; the file has: " + (all.empty() ? std::string("none") : joinNames(all)));
    }
    std::sort(names.begin(), names.end(), naturalLess);
    for (std::size_t k = 0; k < names.size(); ++k) s.steps_.push_back({double(k), spec, names[k], 0});
    s.whole_ = std::move(whole);
  } else if (ext == ".pvd" || ext == ".PVD") {
    s.kind_ = Kind::Collection;
    std::FILE* f = std::fopen(spec.c_str(), "rb");
    if (!f) throw Error("pvd: " + spec + ": " + (fs::exists(spec, ec) ? "cannot be read" : "no such file"));
    std::string text;
    char buf[65536];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
    std::fclose(f);
    s.steps_ = parsePvd(text, spec);
    const fs::path dir = fs::path(spec).parent_path();
    for (auto& st : s.steps_) {
      if (fs::path(st.path).is_relative()) st.path = (dir / st.path).lexically_normal().string();
      st.array = options.array;
    }
  } else if (auto pattern = parseNumberPattern(spec); pattern || !fs::exists(spec, ec)) {
    if (!pattern) throw Error("Series::open: " + spec + ": no such file (nor a printf pattern like run_%04d.vtu)");
    s.kind_ = Kind::Numbered;
    const auto found = findNumbered(*pattern, spec);
    if (found.empty()) throw Error("Series::open: '" + spec + "': no file matches the pattern");
    s.steps_ = numberedSteps(found, *pattern, options.array, s.notes_);
  } else {
    // A file: with digits in its name, its numbered siblings; else a series of one.
    const fs::path p(spec);
    const std::string stem = p.stem().string();
    const std::size_t last = stem.find_last_of("0123456789");
    s.kind_ = Kind::Single;
    if (last != std::string::npos) {
      std::size_t first = last;
      while (first > 0 && std::isdigit(static_cast<unsigned char>(stem[first - 1]))) --first;
      NumberPattern np;
      np.prefix = (p.parent_path() / stem.substr(0, first)).string();
      if (p.parent_path().empty()) np.prefix = stem.substr(0, first);
      np.suffix = stem.substr(last + 1) + p.extension().string();
      np.width = int(last + 1 - first);
      np.zeroPad = stem[first] == '0' && np.width > 1;
      if (!np.zeroPad) np.width = 0;
      auto found = findNumbered(np, spec);
      if (found.size() > 1) {
        s.kind_ = Kind::Numbered;
        s.steps_ = numberedSteps(found, np, options.array, s.notes_);
      }
    }
    if (s.kind_ == Kind::Single) s.steps_.push_back({0.0, spec, options.array, 0});
  }
  s.loadBase();
  return s;
}

TetMesh Series::readStepMesh(std::size_t k) const {
  const SeriesStep& st = steps_.at(k);
  std::error_code ec;
  if (!fs::exists(st.path, ec)) throw Error(st.path + ": no such file");
  ReadOptions ro = options_.read;
  ro.arrays.clear();
  if (!st.array.empty()) ro.arrays = {st.array};
  // No name yet (the base of a series opened without --array): the step keeps only the
  // first array (takeArray), so only that one is read from the file.
  ro.firstArrayOnly = st.array.empty();
  return lockedRead(st.path, ro);
}

namespace {

std::string stepLabel(const Series& s, std::size_t k) {
  return "step " + std::to_string(k) + " (t = " + formatTime(s.step(k).time) + ")";
}

// Keeps only the array called `name` (or the first, for ""), as the mesh's one array.
PointArray takeArray(TetMesh& mesh, const std::string& name) {
  const std::size_t a = mesh.arrayIndex(name);
  PointArray out = std::move(mesh.arrays[a]);
  if (out.values.size() != mesh.vertexCount())
    throw Error(mesh.sourcePath + ": array '" + out.name + "' has " + std::to_string(out.values.size()) +
                " values for " + std::to_string(mesh.vertexCount()) + " vertices");
  mesh.arrays.clear();
  return out;
}

// readMesh would change nothing of a plain tetrahedral .vtu: no other format, no repairs.
bool scalarsOnlyAllowed(const SeriesOptions& o, const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return (o.read.format.empty() || o.read.format == "vtu") && o.read.qFile.empty() && !o.read.sanitize &&
         ext == ".vtu";
}

}  // namespace

bool Series::tryScalarsOnly(std::size_t k, StepData& d) const {
  if (baseTopologyBytes_.empty() || !scalarsOnlyAllowed(options_, steps_[k].path)) return false;
  const auto bytes = readFileBytes(steps_[k].path);
  if (!bytes) return false;
  const auto layout = parseVtuLayout(*bytes);
  if (!layout || layout->points != base_->vertexCount() || storedTopology(*layout, *bytes) != baseTopologyBytes_)
    return false;
  for (const auto& b : layout->blocks)
    if (b.section == "PointData" && b.name == steps_[k].array) {
      auto values = decodeScalars(*layout, b, *bytes);
      if (!values) return false;
      d.scalars = PointArray{b.name, std::move(*values)};
      d.topology = baseKey_;
      d.scalarsOnly = true;
      return true;
    }
  return false;
}

void Series::loadBase() {
  std::vector<std::string> failures;
  for (std::size_t k = 0; k < steps_.size(); ++k) {
    try {
      TetMesh mesh;
      if (whole_) {
        mesh = *whole_;
        mesh.arrays.clear();
        mesh.arrays.push_back(whole_->arrays[whole_->arrayIndex(steps_[k].array)]);
      } else {
        mesh = readStepMesh(k);
        PointArray a = takeArray(mesh, steps_[k].array);
        // "" picked the first array: from now on every step maps that name.
        if (options_.array.empty())
          for (auto& st : steps_) st.array = a.name;
        mesh.arrays.push_back(std::move(a));
      }
      baseStep_ = k;
      baseKey_ = topologyKey(mesh);
      if (!whole_ && scalarsOnlyAllowed(options_, steps_[k].path))
        if (const auto bytes = readFileBytes(steps_[k].path))
          if (const auto layout = parseVtuLayout(*bytes)) baseTopologyBytes_ = storedTopology(*layout, *bytes);
      base_ = std::make_shared<const TetMesh>(std::move(mesh));
      break;
    } catch (const Error& e) {
      failures.push_back(stepLabel(*this, k) + ": " + e.what());
    }
  }
  if (!base_) {
    std::string all;
    for (const auto& f : failures) all += "\n  " + f;
    throw Error("Series::open: " + spec_ + ": no step could be read:" + all);
  }
  for (const auto& f : failures) notes_.push_back("could not read " + f);
}

StepData Series::loadStep(std::size_t k) const {
  if (k >= steps_.size())
    throw Error("Series::loadStep: step " + std::to_string(k) + " of a series of " + std::to_string(steps_.size()));
  const auto t0 = Clock::now();
  StepData d;
  d.step = k;
  d.time = steps_[k].time;
  try {
    if (whole_) {
      d.scalars = whole_->arrays[whole_->arrayIndex(steps_[k].array)];
      d.topology = baseKey_;
    } else if (!tryScalarsOnly(k, d)) {
      TetMesh mesh = readStepMesh(k);
      d.scalars = takeArray(mesh, steps_[k].array);
      d.topology = topologyKey(mesh);
      // Hashes decide quickly; equal hashes are confirmed byte for byte.
      if (!(d.topology == baseKey_ && sameTopology(mesh, *base_))) {
        mesh.arrays.push_back(d.scalars);
        d.mesh = std::make_shared<TetMesh>(std::move(mesh));
      }
    }
  } catch (const Error& e) {
    throw Error("Series::loadStep: " + stepLabel(*this, k) + ": " + e.what());
  }
  d.decodeSeconds = secondsSince(t0);
  return d;
}

}  // namespace ptvr
