#include "io/PvdScanner.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "core/Error.h"
#include "io/NumberFormat.h"

namespace ptvr {

namespace io {

void PvdScanner::fail(int line, const std::string& what) const {
  throw Error("pvd: " + source_ + ": line " + std::to_string(line) + ": " + what);
}

bool PvdScanner::next(XmlTag& tag) {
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

void PvdScanner::countLines(std::size_t upTo) {
  line_ += int(std::count(text_.begin() + std::ptrdiff_t(pos_), text_.begin() + std::ptrdiff_t(upTo), '\n'));
  pos_ = upTo;
}
void PvdScanner::skipTo(std::size_t from, const char* end, int start, const char* what) {
  const std::size_t e = text_.find(end, from);
  if (e == std::string::npos) fail(start, what);
  countLines(e + std::strlen(end));
}
bool PvdScanner::nameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == ':';
}
void PvdScanner::skipSpace(std::size_t& i) {
  while (i < text_.size() && std::isspace(static_cast<unsigned char>(text_[i]))) {
    if (text_[i] == '\n') ++line_;
    ++i;
  }
}
std::string PvdScanner::decodeEntities(const std::string& v, int line) const {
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
void PvdScanner::parseTag(std::size_t lt, XmlTag& tag) {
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

}  // namespace io

std::vector<SeriesStep> parsePvd(const std::string& text, const std::string& source) {
  io::PvdScanner scan(text, source);
  std::vector<io::XmlTag> stack;
  std::vector<SeriesStep> steps;
  std::map<double, int> timeLines;
  bool sawCollection = false, sawRoot = false;
  io::XmlTag tag;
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
        scan.fail(tag.line, "timestep " + io::formatTime(s.time) + " appears twice (also line " +
                                std::to_string(it->second) + "); multi-part collections are not supported");
      if (!steps.empty() && s.time < steps.back().time)
        scan.fail(tag.line, "timestep " + io::formatTime(s.time) + " comes after " + io::formatTime(steps.back().time) +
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

}  // namespace ptvr
