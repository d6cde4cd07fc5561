#include "render/RendererParams.h"

#include <algorithm>
#include <set>

#include "core/Error.h"
#include "core/JoinNames.h"

namespace ptvr {

namespace {

std::string validKeys(const RendererParams& declared) {
  return declared.empty() ? std::string("none (it takes no parameters)") : joinNames(paramKeys(declared));
}

bool isOptionName(const std::string& key) {
  if (key.empty() || !(key[0] >= 'a' && key[0] <= 'z')) return false;
  return std::all_of(key.begin(), key.end(),
                     [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-'; });
}

}  // namespace

const RendererParam* findParam(const RendererParams& declared, std::string_view key) {
  for (const auto& p : declared)
    if (p.key == key) return &p;
  return nullptr;
}

std::vector<std::string> paramKeys(const RendererParams& declared) {
  std::vector<std::string> keys;
  for (const auto& p : declared) keys.push_back(p.key);
  return keys;
}

void checkParams(const std::string& renderer, const RendererParams& declared, const ParamValues& given) {
  for (const auto& [key, value] : given) {
    const RendererParam* p = findParam(declared, key);
    if (!p)
      throw Error("--" + key + ": renderer '" + renderer + "' has no parameter '" + key +
                  "'; valid: " + validKeys(declared));
    if (std::find(p->values.begin(), p->values.end(), value) == p->values.end())
      throw Error("--" + key + ": unknown value '" + value + "'; valid: " + joinNames(p->values) +
                  " (renderer '" + renderer + "')");
  }
}

const std::string& paramValue(const std::string& renderer, const RendererParams& declared,
                              const ParamValues& given, std::string_view key) {
  const RendererParam* p = findParam(declared, key);
  if (!p)
    throw Error("paramValue: renderer '" + renderer + "' has no parameter '" + std::string(key) +
                "'; valid: " + validKeys(declared));
  const auto it = given.find(p->key);
  return it == given.end() ? p->defaultValue : it->second;
}

void checkDeclaration(const std::string& renderer, const RendererParams& declared) {
  const std::string where = "renderer '" + renderer + "': parameter '";
  std::set<std::string> keys;
  for (const auto& p : declared) {
    if (!isOptionName(p.key))
      throw Error(where + p.key + "': not usable as an option name ([a-z][a-z0-9-]*)");
    if (!keys.insert(p.key).second) throw Error(where + p.key + "' is declared twice");
    if (p.values.empty()) throw Error(where + p.key + "' has no values");
    std::set<std::string> values;
    for (const auto& v : p.values) {
      // Bench mode names are "renderer/sorter/key=value" and lists are comma-separated.
      if (v.empty() || v.find_first_of(" \t\n,/=") != std::string::npos)
        throw Error(where + p.key + "': value '" + v + "' is empty or holds whitespace , / or =");
      if (!values.insert(v).second) throw Error(where + p.key + "': value '" + v + "' is declared twice");
    }
    if (!values.count(p.defaultValue))
      throw Error(where + p.key + "': the default '" + p.defaultValue + "' is not one of " +
                  joinNames(p.values));
    if (p.description.empty()) throw Error(where + p.key + "' has no description");
  }
}

}  // namespace ptvr
