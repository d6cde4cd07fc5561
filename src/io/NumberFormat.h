#pragma once
// Small text helpers shared by the readers, the series and describeMesh (not part of the
// API).
#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace ptvr::io {

// 1234567 -> "1,234,567": the counts in messages and `ptvr info` are read by people.
inline std::string withCommas(std::size_t n) {
  const std::string digits = std::to_string(n);
  std::string s;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) s += ',';
    s += digits[i];
  }
  return s;
}

// 5767168 -> "5.5 MiB": sizes in messages and reports.
inline std::string mib(double bytes) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.1f MiB", bytes / (1024.0 * 1024.0));
  return buf;
}

// Appends `item` to the list `s`, separated by `sep` (written without `"lit" + string`,
// which trips GCC 12's -Wrestrict false positive).
inline void appendItem(std::string& s, const std::string& item, const char* sep = ", ") {
  if (!s.empty()) s += sep;
  s += item;
}

// File content quoted in a message: printable ASCII as it is, other bytes as \xNN (no raw
// binary on the terminal), at most `max` bytes and "..." after.
inline std::string printable(std::string_view text, std::size_t max = 40) {
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < max; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += char(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", unsigned(c));
      out += buf;
    }
  }
  if (text.size() > max) out += "...";
  return out;
}

// A time value in messages, as printf's %g writes it (0.5, 10, 1e+06).
inline std::string formatTime(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", t);
  return buf;
}

}  // namespace ptvr::io
