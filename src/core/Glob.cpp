#include "core/Glob.h"

#include <cstddef>
#include <optional>

namespace ptvr {
namespace {

using uchar = unsigned char;

// The classes of the C locale, spelled out so that a setlocale() elsewhere in the
// process cannot change what a pattern means.
std::optional<bool> inClass(std::string_view name, uchar c) {
  const bool upper = c >= 'A' && c <= 'Z', lower = c >= 'a' && c <= 'z', digit = c >= '0' && c <= '9';
  const bool alpha = upper || lower, graph = c > 0x20 && c < 0x7f;
  if (name == "alnum") return alpha || digit;
  if (name == "alpha") return alpha;
  if (name == "blank") return c == ' ' || c == '\t';
  if (name == "cntrl") return c < 0x20 || c == 0x7f;
  if (name == "digit") return digit;
  if (name == "graph") return graph;
  if (name == "lower") return lower;
  if (name == "print") return graph || c == ' ';
  if (name == "punct") return graph && !alpha && !digit;
  if (name == "space") return c == ' ' || (c >= '\t' && c <= '\r');
  if (name == "upper") return upper;
  if (name == "xdigit") return digit || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
  return std::nullopt;
}

// What a '[' at pattern[open] does to the text character c.
struct SetMatch {
  enum Kind { Hit, Miss, Literal, Fail } kind;  // Literal: no ']' closes it, a plain '['
  std::size_t end = 0;                           // Hit: just past the closing ']'
};

SetMatch matchSet(std::string_view pat, std::size_t open, uchar c) {
  const std::size_t size = pat.size();
  std::size_t i = open + 1;
  const bool negate = i < size && (pat[i] == '!' || pat[i] == '^');
  if (negate) ++i;
  // Once a member hit, the rest is only read to find the closing ']': like fnmatch, an
  // unknown class name after a hit does not fail the set.
  bool hit = false;
  auto fail = [&] { return SetMatch{SetMatch::Fail}; };
  // One character of the set, possibly the start or end of a range: plain, escaped or
  // [.c.]; nullopt when ill-formed.
  auto character = [&](std::size_t& at) -> std::optional<uchar> {
    if (pat[at] == '\\') {
      if (at + 1 >= size) return std::nullopt;
      at += 2;
      return uchar(pat[at - 1]);
    }
    if (pat[at] == '[' && at + 1 < size && pat[at + 1] == '.') {
      const std::size_t close = pat.find(".]", at + 2);
      if (close != at + 3) return std::nullopt;  // unterminated, or several characters
      at = close + 2;
      return uchar(pat[close - 1]);
    }
    return uchar(pat[at++]);
  };
  for (bool first = true;; first = false) {
    if (i >= size) return {SetMatch::Literal};
    if (pat[i] == ']' && !first) break;
    if (pat.compare(i, 2, "[:") == 0) {
      std::size_t j = i + 2;
      while (j < size && pat[j] >= 'a' && pat[j] <= 'z') ++j;
      if (pat.compare(j, 2, ":]") == 0) {
        const auto in = inClass(pat.substr(i + 2, j - i - 2), c);
        if (!in && !hit) return fail();
        hit = hit || (in && *in);
        i = j + 2;
        continue;
      }
    }
    if (i + 4 < size && pat.compare(i, 2, "[=") == 0 && pat.compare(i + 3, 2, "=]") == 0) {
      hit = hit || uchar(pat[i + 2]) == c;
      i += 5;
      continue;
    }
    const auto lo = character(i);
    if (!lo) return fail();
    if (i + 1 == size && pat[i] == '-') return fail();  // a range with no end
    if (i + 1 < size && pat[i] == '-' && pat[i + 1] != ']') {
      ++i;
      const auto hi = character(i);
      if (!hi) return fail();
      hit = hit || (*lo <= c && c <= *hi);
    } else {
      hit = hit || *lo == c;
    }
  }
  return {hit != negate ? SetMatch::Hit : SetMatch::Miss, i + 1};
}

// Whether the one-character piece at pattern[p] (anything but '*') matches c; `next` is
// then the piece after it.
bool matchPiece(std::string_view pat, std::size_t p, uchar c, std::size_t& next) {
  switch (pat[p]) {
    case '?':
      next = p + 1;
      return true;
    case '\\':
      if (p + 1 >= pat.size()) return false;
      next = p + 2;
      return uchar(pat[p + 1]) == c;
    case '[': {
      const SetMatch m = matchSet(pat, p, c);
      if (m.kind == SetMatch::Literal) break;
      next = m.end;
      return m.kind == SetMatch::Hit;
    }
    default:
      break;
  }
  next = p + 1;
  return uchar(pat[p]) == c;
}

}  // namespace

bool globMatch(std::string_view pattern, std::string_view text) {
  // Every piece but '*' takes one character, so one backtrack point, at the last '*',
  // is enough: a later '*' can absorb whatever an earlier one would have taken.
  std::size_t p = 0, n = 0, star = std::string_view::npos, starN = 0;
  while (n < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      starN = n;
      continue;
    }
    std::size_t next = 0;
    if (p < pattern.size() && matchPiece(pattern, p, uchar(text[n]), next)) {
      p = next;
      ++n;
      continue;
    }
    if (star == std::string_view::npos) return false;
    p = star + 1;
    n = ++starN;
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

bool hasGlobChars(std::string_view text) { return text.find_first_of("*?[") != std::string_view::npos; }

}  // namespace ptvr
