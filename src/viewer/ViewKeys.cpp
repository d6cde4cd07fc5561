#include "viewer/ViewKeys.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"
#include "core/IsoSurface.h"
#include "core/JoinNames.h"
#include "render/RendererParams.h"
#include "scene/IsoOptionText.h"
#include "scene/OptionParse.h"

namespace ptvr::viewer {

namespace {

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

std::vector<std::string> declaredKeys(const RendererEntries& renderers) {
  std::vector<std::string> keys;
  for (const auto& [name, entry] : renderers)
    for (const auto& k : paramKeys(entry.params))
      if (!contains(keys, k)) keys.push_back(k);
  return keys;
}

std::vector<std::string> setKeys(const RendererEntries& renderers) {
  std::vector<std::string> keys = {"tf", "sorter", "renderer"};
  for (const auto& k : declaredKeys(renderers))
    if (!contains(keys, k)) keys.push_back(k);
  for (const char* k : {"opacity", "moving", "iso", "light", "volume", "loop"}) keys.push_back(k);
  return keys;
}

std::vector<std::string> declaredValues(const RendererEntries& renderers, const std::string& key) {
  std::vector<std::string> values;
  for (const auto& [name, entry] : renderers)
    if (const RendererParam* p = findParam(entry.params, key))
      for (const auto& v : p->values)
        if (!contains(values, v)) values.push_back(v);
  return values;
}

double parseOpacityScale(const std::string& text) {
  const std::optional<double> v = scene::finiteNumber(text);
  if (!v) throw Error("set opacity: '" + text + "' is not a finite number");
  if (!(*v > 0)) throw Error("set opacity: the scale must be positive, got " + text);
  return *v;
}

bool parseOnOff(const std::string& key, const std::string& text) {
  if (text != "on" && text != "off") throw Error("set " + key + ": expected on or off, got '" + text + "'");
  return text == "on";
}

void checkSet(const RendererEntries& renderers, const std::string& key, const std::string& value) {
  const auto keys = setKeys(renderers);
  if (!contains(keys, key)) throw Error("set: unknown key '" + key + "'; valid: " + joinNames(keys));
  if (key == "moving" || key == "volume" || key == "loop") parseOnOff(key, value);
  // "none" removes every iso-surface.
  if (key == "iso" && value != "none") parseIsoSurfaces("set iso", value);
  if (key == "light") parseLight("set light", value);
  if (key == "opacity") parseOpacityScale(value);
  if (const auto values = declaredValues(renderers, key); !values.empty() && !contains(values, value))
    throw Error("set " + key + ": unknown value '" + value + "'; valid: " + joinNames(values));
}

}  // namespace ptvr::viewer
