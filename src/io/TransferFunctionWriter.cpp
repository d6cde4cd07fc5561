// io/TransferFunctionFile.h: writing ParaView presets.
#include <cstdio>
#include <fstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "core/TempFileGuard.h"
#include "io/TransferFunctionFile.h"

namespace ptvr {

std::string formatParaViewPreset(const TransferFunctionNodes& nodes) {
  nlohmann::ordered_json p;
  p["Name"] = nodes.name.empty() ? std::string("ptvr") : nodes.name;
  p["Creator"] = "ptvr view";
  p["ColorSpace"] = paraViewColorSpaceName(nodes.space);
  if (nodes.space == TransferFunction::ColorSpace::HSVWrap) p["HSVWrap"] = 1;
  nlohmann::ordered_json rgb = nlohmann::ordered_json::array();
  for (const auto& c : nodes.colour)
    for (double v : {c.x, c.rgb.r, c.rgb.g, c.rgb.b}) rgb.push_back(v);
  p["RGBPoints"] = std::move(rgb);
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const auto& o : nodes.opacity)
    for (double v : {o.x, o.opacity, o.midpoint, o.sharpness}) points.push_back(v);
  p["Points"] = std::move(points);
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  list.push_back(std::move(p));
  return list.dump(2) + "\n";
}

void writeParaViewPreset(const TransferFunctionNodes& nodes, const std::string& path) {
  const std::string text = formatParaViewPreset(nodes);
  parseParaViewPresetNodes(text, path + " (before writing)");  // what we would not read back
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const TempFileGuard guard(tmp);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      std::remove(tmp.c_str());
      throw Error("writeParaViewPreset: " + path + ": cannot write the file");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw Error("writeParaViewPreset: " + path + ": cannot rename the temporary onto it");
  }
}

}  // namespace ptvr
