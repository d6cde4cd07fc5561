#include "scene/IsoOptionText.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include "core/Error.h"
#include "scene/OptionParse.h"

namespace ptvr {

namespace {

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, sep)) out.push_back(item);
  if (!text.empty() && text.back() == sep) out.emplace_back();
  return out;
}

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

bool parseNumber(const std::string& text, double& out) {
  const std::optional<double> v = scene::finiteNumber(text);
  if (v) out = *v;
  return v.has_value();
}

const std::pair<const char*, glm::dvec3> kNamedColors[] = {
    {"white", {1, 1, 1}},       {"black", {0, 0, 0}},      {"red", {1, 0, 0}},
    {"green", {0, 1, 0}},       {"blue", {0, 0, 1}},       {"yellow", {1, 1, 0}},
    {"cyan", {0, 1, 1}},        {"magenta", {1, 0, 1}},    {"orange", {1, 0.5, 0}},
    {"gray", {0.5, 0.5, 0.5}},  {"grey", {0.5, 0.5, 0.5}},
};

bool parseColor(const std::string& text, glm::dvec3& out) {
  std::string t = trim(text);
  for (auto& ch : t) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  for (const auto& [name, rgb] : kNamedColors)
    if (t == name) {
      out = rgb;
      return true;
    }
  if (!t.empty() && t[0] == '#') t = t.substr(1);
  if (t.size() != 6) return false;
  for (char ch : t)
    if (!std::isxdigit(static_cast<unsigned char>(ch))) return false;
  for (int k = 0; k < 3; ++k) out[k] = double(std::stoi(t.substr(2 * std::size_t(k), 2), nullptr, 16)) / 255.0;
  return true;
}

}  // namespace

std::vector<IsoSurface> parseIsoSurfaces(const std::string& option, const std::string& text) {
  std::vector<IsoSurface> out;
  if (trim(text).empty()) return out;
  std::size_t index = 0;
  for (const std::string& item : split(text, ',')) {
    const auto fields = split(item, ':');
    const std::string where = option + ": '" + text + "': item " + std::to_string(index + 1) +
                              " '" + item + "'";
    if (fields.empty() || fields.size() > 3)
      throw Error(where + ": expected value[:colour[:opacity]]");
    IsoSurface iso;
    if (!parseNumber(fields[0], iso.value)) throw Error(where + ": '" + fields[0] + "' is not a finite number");
    iso.color = isoPaletteColor(index);
    if (fields.size() >= 2 && !trim(fields[1]).empty() && !parseColor(fields[1], iso.color))
      throw Error(where + ": colour '" + fields[1] +
                  "' is not a name (white, black, red, green, blue, yellow, cyan, magenta, "
                  "orange, gray) or #rrggbb");
    if (fields.size() == 3) {
      if (!parseNumber(fields[2], iso.opacity) || iso.opacity < 0 || iso.opacity > 1)
        throw Error(where + ": opacity '" + fields[2] + "' must be a number in [0,1]");
    }
    out.push_back(iso);
    ++index;
  }
  return out;
}

std::string formatIsoSurfaces(const std::vector<IsoSurface>& surfaces) {
  std::string out;
  for (const auto& s : surfaces) {
    char buf[96];
    const auto byte = [](double c) { return int(std::lround(std::clamp(c, 0.0, 1.0) * 255.0)); };
    std::snprintf(buf, sizeof buf, "%.9g:#%02x%02x%02x:%.6g", s.value, byte(s.color.r),
                  byte(s.color.g), byte(s.color.b), s.opacity);
    if (!out.empty()) out += ',';
    out += buf;
  }
  return out;
}

Light parseLight(const std::string& option, const std::string& text) {
  Light light;
  const auto parts = split(text, ':');
  if (parts.empty() || parts.size() > 2)
    throw Error(option + ": '" + text + "': expected headlight, none or x,y,z, optionally followed by "
                ":ambient,diffuse,specular,shininess");
  const std::string where = trim(parts[0]);
  if (where == "none") {
    if (parts.size() == 2)
      throw Error(option + ": '" + text + "': none takes no material (it is ambient 1, diffuse 0, specular 0)");
    light.headlight = true;
    light.ambient = 1.0;
    light.diffuse = 0.0;
    light.specular = 0.0;
    return light;
  }
  if (where == "headlight") {
    light.headlight = true;
  } else {
    const auto xyz = split(where, ',');
    if (xyz.size() != 3) throw Error(option + ": '" + text + "': '" + where + "' is not headlight or x,y,z");
    light.headlight = false;
    for (int k = 0; k < 3; ++k)
      if (!parseNumber(xyz[std::size_t(k)], light.position[k]))
        throw Error(option + ": '" + text + "': '" + xyz[std::size_t(k)] + "' is not a finite number");
  }
  if (parts.size() == 2) {
    const auto terms = split(parts[1], ',');
    if (terms.size() != 4)
      throw Error(option + ": '" + text + "': the material needs four numbers ambient,diffuse,specular,shininess");
    double v[4];
    for (int k = 0; k < 4; ++k)
      if (!parseNumber(terms[std::size_t(k)], v[k]) || v[k] < 0)
        throw Error(option + ": '" + text + "': '" + terms[std::size_t(k)] + "' is not a number >= 0");
    light.ambient = v[0];
    light.diffuse = v[1];
    light.specular = v[2];
    light.shininess = v[3];
  }
  return light;
}

}  // namespace ptvr
