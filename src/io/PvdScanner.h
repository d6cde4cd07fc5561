#pragma once
// ParaView collections (.pvd) without an XML library: a small tag scanner that counts
// lines, so every error names the line ("pvd: run.pvd: line 7: ..."), and parsePvd() on
// top of it. The scanner also reads the XML header of a .vtu for the scalar fast path
// (io/VtuAppendedData.h).
#include <map>
#include <string>
#include <vector>

#include "io/SeriesStep.h"

namespace ptvr {

// Parses .pvd text; `source` names the file in messages ("pvd: run.pvd: line 7: ...").
// Paths are returned as written (relative ones are resolved by Series::open).
std::vector<SeriesStep> parsePvd(const std::string& text, const std::string& source);

namespace io {

struct XmlTag {
  std::string name;
  std::map<std::string, std::string> attributes;  // entities decoded
  bool closing = false, selfClosing = false;
  int line = 0;
};

// Element tags of XML text, one after the other. Text between tags is not kept; the five
// predefined entities and ASCII character references are decoded in attribute values.
// `text` must outlive the scanner.
class PvdScanner {
public:
  PvdScanner(const std::string& text, const std::string& source) : text_(text), source_(source) {}

  // Throws the Error "pvd: <source>: line <line>: <what>".
  [[noreturn]] void fail(int line, const std::string& what) const;

  // The next element tag, skipping text, comments, declarations and processing
  // instructions; false at the end of the text.
  bool next(XmlTag& tag);

private:
  void countLines(std::size_t upTo);
  void skipTo(std::size_t from, const char* end, int start, const char* what);
  static bool nameChar(char c);
  void skipSpace(std::size_t& i);
  std::string decodeEntities(const std::string& v, int line) const;
  void parseTag(std::size_t lt, XmlTag& tag);

  const std::string& text_;
  std::string source_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace io
}  // namespace ptvr
