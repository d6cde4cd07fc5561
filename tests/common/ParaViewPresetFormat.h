#pragma once
// What ParaView 5.11 accepts in a colour-map preset file, checked key by key and type by
// type, so that a preset ptvr writes and ParaView would reject fails a test. The rules
// are ParaView's own: vtkSMTransferFunctionPresets reads a JSON list of objects, each
// with a string "Name"; vtkSMTransferFunctionProxy::ApplyPreset sets the properties it
// names: "ColorSpace" one of the enumeration's texts (utilities_remotingviews.xml:
// RGB, HSV, Lab, Diverging, Lab/CIEDE2000, Step), "HSVWrap" an integer, "RGBPoints"
// numbers in groups of 4 (x, r, g, b) with x not decreasing and colours in [0,1],
// "Points" numbers in groups of 4 (x, opacity, midpoint, sharpness) with midpoint and
// sharpness in [0,1]. Returns the problems found, empty when ParaView would take it.
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ptvr::test {

inline std::vector<std::string> paraViewPresetProblems(const std::string& text) {
  std::vector<std::string> bad;
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    return {std::string("not JSON: ") + e.what()};
  }
  if (!doc.is_array() || doc.empty()) return {"not a non-empty list of presets"};
  const std::set<std::string> spaces{"RGB", "HSV", "Lab", "Diverging", "Lab/CIEDE2000", "Step"};
  const std::set<std::string> known{"Name", "Creator", "ColorSpace", "HSVWrap", "RGBPoints", "Points", "NanColor",
                                    "NanOpacity", "UseLogScale", "DefaultMap", "Source", "License"};
  for (std::size_t k = 0; k < doc.size(); ++k) {
    const nlohmann::json& p = doc[k];
    const std::string at = "preset " + std::to_string(k) + ": ";
    if (!p.is_object()) {
      bad.push_back(at + "not an object");
      continue;
    }
    for (const auto& [key, v] : p.items())
      if (!known.count(key)) bad.push_back(at + "unknown key " + key);
    if (!p.contains("Name") || !p["Name"].is_string()) bad.push_back(at + "Name missing or not a string");
    if (p.contains("Creator") && !p["Creator"].is_string()) bad.push_back(at + "Creator not a string");
    if (p.contains("ColorSpace") && (!p["ColorSpace"].is_string() || !spaces.count(p["ColorSpace"].get<std::string>())))
      bad.push_back(at + "ColorSpace not one of ParaView's");
    if (p.contains("HSVWrap") && !p["HSVWrap"].is_number_integer()) bad.push_back(at + "HSVWrap not an integer");
    if (!p.contains("RGBPoints")) bad.push_back(at + "RGBPoints missing");
    for (const char* key : {"RGBPoints", "Points"}) {
      if (!p.contains(key)) continue;
      const auto& a = p[key];
      if (!a.is_array() || a.empty() || a.size() % 4 != 0) {
        bad.push_back(at + key + " not a list of 4-tuples");
        continue;
      }
      bool numbers = true;
      for (const auto& v : a) numbers = numbers && v.is_number();
      if (!numbers) {
        bad.push_back(at + key + " holds something other than numbers");
        continue;
      }
      for (std::size_t i = 0; i < a.size(); i += 4) {
        if (i > 0 && a[i].get<double>() < a[i - 4].get<double>()) bad.push_back(at + key + " x decreases");
        const bool rgb = std::string(key) == "RGBPoints";
        for (std::size_t j = rgb ? 1 : 2; j < 4; ++j)
          if (!(a[i + j].get<double>() >= 0 && a[i + j].get<double>() <= 1))
            bad.push_back(at + key + " value outside [0,1] at " + std::to_string(i + j));
        if (!rgb && !(a[i + 1].get<double>() >= 0)) bad.push_back(at + "Points opacity negative");
      }
    }
  }
  return bad;
}

}  // namespace ptvr::test
