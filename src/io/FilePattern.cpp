#include "io/FilePattern.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "core/Error.h"

namespace ptvr {

namespace fs = std::filesystem;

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

namespace io {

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

std::optional<NumberPattern> siblingPattern(const std::string& path) {
  const fs::path p(path);
  const std::string stem = p.stem().string();
  const std::size_t last = stem.find_last_of("0123456789");
  if (last == std::string::npos) return std::nullopt;
  std::size_t first = last;
  while (first > 0 && std::isdigit(static_cast<unsigned char>(stem[first - 1]))) --first;
  NumberPattern np;
  np.prefix = (p.parent_path() / stem.substr(0, first)).string();
  if (p.parent_path().empty()) np.prefix = stem.substr(0, first);
  np.suffix = stem.substr(last + 1) + p.extension().string();
  np.width = int(last + 1 - first);
  np.zeroPad = stem[first] == '0' && np.width > 1;
  if (!np.zeroPad) np.width = 0;
  return np;
}

}  // namespace io
}  // namespace ptvr
