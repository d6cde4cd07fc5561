#include "io/TransferFunctionFile.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "core/NumberText.h"
#include "core/JoinNames.h"
#include "ptvr_presets.h"

namespace ptvr {

namespace {

TransferFunction::ColorSpace parseColorSpace(const std::string& name, const std::string& where) {
  std::string s = name;
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
  using CS = TransferFunction::ColorSpace;
  if (s == "rgb") return CS::RGB;
  if (s == "hsv") return CS::HSV;
  if (s == "lab") return CS::Lab;
  // ParaView's presets write "CIELAB", its proxies "Lab/CIEDE2000": VTK's CIEDE2000 path.
  if (s == "cielab" || s == "lab/ciede2000") return CS::CIEDE2000;
  if (s == "diverging") return CS::Diverging;
  if (s == "step") return CS::Step;
  throw Error(where + ": ColorSpace '" + name +
              "' is not supported; use one of RGB, HSV, Lab, CIELAB (Lab/CIEDE2000), Diverging, Step");
}

std::vector<double> numbers(const nlohmann::json& obj, const char* key, const std::string& where) {
  const auto& a = obj.at(key);
  if (!a.is_array()) throw Error(where + ": " + key + " is not a list of numbers");
  std::vector<double> v;
  v.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_number())
      throw Error(where + ": " + key + " entry " + std::to_string(i) + " is not a number");
    v.push_back(a[i].get<double>());
    if (!std::isfinite(v.back()))
      throw Error(where + ": " + key + " entry " + std::to_string(i) + " is not finite");
  }
  if (v.size() % 4 != 0)
    throw Error(where + ": " + key + " has " + std::to_string(v.size()) +
                " numbers, not a multiple of 4");
  if (v.empty()) throw Error(where + ": " + key + " is empty");
  for (std::size_t i = 4; i < v.size(); i += 4)
    if (v[i] < v[i - 4])
      throw Error(where + ": " + key + " node " + std::to_string(i / 4) + " has x = " + messageNumber(v[i]) +
                  ", below the previous node's " + messageNumber(v[i - 4]) + " (x must not decrease)");
  return v;
}

}  // namespace

TransferFunctionNodes parseParaViewPresetNodes(const std::string& text, const std::string& source,
                                               const std::string& presetName) {
  const std::string where = "TransferFunction: " + source;
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(where + ": not valid JSON at byte " + std::to_string(e.byte) + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {  // e.g. a number that overflows a double
    throw Error(where + ": not valid JSON: " + e.what());
  }
  // ParaView exports a list of presets; a single object is accepted too.
  const nlohmann::json* preset = nullptr;
  if (doc.is_object()) {
    preset = &doc;
  } else if (doc.is_array()) {
    if (doc.empty()) throw Error(where + ": the preset list is empty");
    std::string names;
    for (std::size_t i = 0; i < doc.size(); ++i) {
      if (!doc[i].is_object())
        throw Error(where + ": preset list entry " + std::to_string(i) + " is not an object");
      const std::string n = doc[i].contains("Name") && doc[i]["Name"].is_string()
                                ? doc[i]["Name"].get<std::string>()
                                : std::string();
      if (!preset && (presetName.empty() || n == presetName)) preset = &doc[i];
      names += (names.empty() ? "'" : ", '") + n + "'";
    }
    if (!preset) throw Error(where + ": no preset Name '" + presetName + "'; the file has " + names);
  } else {
    throw Error(where + ": expected a preset object or a list of them");
  }
  const nlohmann::json& p = *preset;
  if (!p.contains("RGBPoints")) {
    if (p.contains("IndexedColors"))
      throw Error(where + ": RGBPoints missing (categorical IndexedColors presets are not supported)");
    throw Error(where + ": RGBPoints missing");
  }
  const std::vector<double> rgbPoints = numbers(p, "RGBPoints", where);
  using ColorSpace = TransferFunction::ColorSpace;
  ColorSpace space = ColorSpace::RGB;
  if (p.contains("ColorSpace")) {
    if (!p["ColorSpace"].is_string()) throw Error(where + ": ColorSpace is not a string");
    space = parseColorSpace(p["ColorSpace"].get<std::string>(), where);
  }
  // HSVWrap: ParaView's default is 0 (vtkSMTransferFunctionProxy::ApplyPreset).
  if (p.contains("HSVWrap")) {
    const auto& w = p["HSVWrap"];
    if (!(w.is_number_integer() || w.is_boolean()))
      throw Error(where + ": HSVWrap is not 0 or 1");
    if ((w.is_boolean() ? w.get<bool>() : w.get<long long>() != 0) && space == ColorSpace::HSV)
      space = ColorSpace::HSVWrap;
  }
  std::vector<TransferFunction::ColorNode> colour;
  for (std::size_t i = 0; i < rgbPoints.size(); i += 4) {
    const glm::dvec3 c{rgbPoints[i + 1], rgbPoints[i + 2], rgbPoints[i + 3]};
    for (int k = 0; k < 3; ++k)
      if (c[k] < 0 || c[k] > 1)
        throw Error(where + ": RGBPoints node " + std::to_string(i / 4) + " has colour (" +
                    messageNumber(c.r) + ", " + messageNumber(c.g) + ", " + messageNumber(c.b) + ") outside [0,1]");
    colour.push_back({rgbPoints[i], c});
  }
  std::vector<double> points;
  if (p.contains("Points")) {
    points = numbers(p, "Points", where);
  } else {
    // ParaView's default opacity: a ramp from 0 to 1 over the colour range.
    points = {colour.front().x, 0.0, 0.5, 0.0, colour.back().x, 1.0, 0.5, 0.0};
  }
  std::vector<TransferFunction::OpacityNode> opacity;
  for (std::size_t i = 0; i < points.size(); i += 4) {
    const std::string node = "Points node " + std::to_string(i / 4);
    if (points[i + 1] < 0)
      throw Error(where + ": " + node + " has opacity " + messageNumber(points[i + 1]) + " (must be ≥ 0)");
    if (points[i + 2] < 0 || points[i + 2] > 1)
      throw Error(where + ": " + node + " has midpoint " + messageNumber(points[i + 2]) + " outside [0,1]");
    if (points[i + 3] < 0 || points[i + 3] > 1)
      throw Error(where + ": " + node + " has sharpness " + messageNumber(points[i + 3]) + " outside [0,1]");
    opacity.push_back({points[i], points[i + 1], points[i + 2], points[i + 3]});
  }

  TransferFunctionNodes nodes;
  nodes.space = space;
  nodes.colour = std::move(colour);
  nodes.opacity = std::move(opacity);
  if (p.contains("Name") && p["Name"].is_string()) nodes.name = p["Name"].get<std::string>();
  return nodes;
}

TransferFunction parseParaViewPreset(const std::string& text, const std::string& source,
                                     const std::string& presetName) {
  return parseParaViewPresetNodes(text, source, presetName).build();
}

TransferFunctionNodes readParaViewPresetNodes(const std::string& path, const std::string& presetName) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("TransferFunction: " + path + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseParaViewPresetNodes(text.str(), path, presetName);
}

TransferFunction readParaViewPreset(const std::string& path, const std::string& presetName) {
  return readParaViewPresetNodes(path, presetName).build();
}

TransferFunction loadTransferFunction(const std::string& nameOrPath) {
  return loadTransferFunctionNodes(nameOrPath).build();
}

TransferFunctionNodes loadTransferFunctionNodes(const std::string& nameOrPath) {
  for (const std::string& key : {nameOrPath, nameOrPath + ".json"}) {
    if (const auto data = ptvr::presets::find(key)) {
      TransferFunctionNodes nodes = parseParaViewPresetNodes(std::string(*data), "preset " + key);
      if (nodes.name.empty()) nodes.name = key.substr(0, key.size() - 5);
      return nodes;
    }
  }
  std::ifstream probe(nameOrPath);
  if (!probe) {
    throw Error("TransferFunction::load: '" + nameOrPath + "' is neither a shipped preset (" +
                joinNames(shippedPresetNames()) + ") nor a readable file");
  }
  return readParaViewPresetNodes(nameOrPath);
}

bool isShippedPreset(const std::string& name) {
  for (const auto& p : shippedPresetNames())
    if (name == p || name == p + ".json") return true;
  return false;
}

std::vector<std::string> shippedPresetNames() {
  std::vector<std::string> names;
  for (const auto n : ptvr::presets::names()) {
    std::string s(n);
    if (s.size() > 5 && s.ends_with(".json")) s.resize(s.size() - 5);
    names.push_back(s);
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace ptvr
