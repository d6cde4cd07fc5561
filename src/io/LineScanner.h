#pragma once
// Line-oriented tokenizer for the text mesh formats (.off, AVS UCD): skips blank lines
// and '#' comments, splits on whitespace, and remembers the line number so that every
// message can say where the file went wrong. Internal to ptvr_io.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "core/Error.h"
#include "io/NumberFormat.h"

namespace ptvr::io {

// Walks the file line by line, skipping blank and comment lines, and splits each line
// into whitespace-separated tokens; remembers the line number for messages.
class LineScanner {
public:
  // `where` starts every message, e.g. "readOff: mesh.off".
  LineScanner(std::string text, std::string where) : text_(std::move(text)), where_(std::move(where)) {}

  // Next non-blank, non-comment line, whole (without the newline); false at the end.
  bool nextLine(std::string_view& line) {
    while (pos_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
      line = std::string_view(text_.data() + pos_, end - pos_);
      pos_ = end + 1;
      ++line_;
      while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.remove_suffix(1);
      while (!line.empty() && std::isspace(static_cast<unsigned char>(line.front()))) line.remove_prefix(1);
      if (!line.empty() && line[0] != '#') return true;
    }
    return false;
  }

  // Next non-blank, non-comment line split into tokens; false at end of file.
  bool next(std::vector<std::string_view>& tokens) {
    std::string_view line;
    tokens.clear();
    if (!nextLine(line)) return false;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      std::size_t j = i;
      while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
      if (j > i) tokens.push_back(line.substr(i, j - i));
      i = j;
    }
    return true;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(where_ + ": line " + std::to_string(line_) + ": " + what);
  }
  [[noreturn]] void failAtEnd(const std::string& what) const {
    throw Error(where_ + ": file ends at line " + std::to_string(line_) + ": " +
                what);
  }

  // A number; `nonFinite` lets nan/inf (and values beyond float range) through, for
  // --sanitize to deal with, instead of failing here.
  double number(std::string_view token, const char* what, bool nonFinite = false) const {
    double value = 0;
    if (token.size() > 1 && token[0] == '+') token.remove_prefix(1);  // from_chars rejects '+'

    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec == std::errc::result_out_of_range && ptr == token.data() + token.size() && nonFinite)
      return std::numeric_limits<double>::infinity();
    if (ec == std::errc::result_out_of_range)
      fail(std::string(what) + " '" + printable(token) + "' is out of range");
    if (ec != std::errc() || ptr != token.data() + token.size())
      fail(std::string(what) + " '" + printable(token) + "' is not a number");
    if (!nonFinite && (!std::isfinite(value) || !std::isfinite(static_cast<float>(value))))
      fail(std::string(what) + " '" + printable(token) +
           "' is not finite (or too large for a float); --sanitize drops the cells that use it");
    return value;
  }

  long long integer(std::string_view token, const char* what) const {
    long long value = 0;
    if (token.size() > 1 && token[0] == '+') token.remove_prefix(1);
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec == std::errc::result_out_of_range)
      fail(std::string(what) + " '" + printable(token) + "' is out of range");
    if (ec != std::errc() || ptr != token.data() + token.size())
      fail(std::string(what) + " '" + printable(token) + "' is not an integer");
    return value;
  }

  // Bytes not yet scanned, to check a header's counts against what the file can hold.
  std::size_t remaining() const { return pos_ < text_.size() ? text_.size() - pos_ : 0; }

  std::size_t line() const { return line_; }

private:
  std::string text_;
  std::string where_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
};

}  // namespace ptvr::io
