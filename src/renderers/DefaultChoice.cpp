#include "renderers/DefaultChoice.h"

#include <algorithm>
#include <iterator>
#include <set>

#include "core/Error.h"
#include "core/JoinNames.h"
#include "gl/DeviceProbe.h"

namespace ptvr {

namespace {

// The renderers (other than the reference) that take `key`: a sorter, or a parameter.
std::set<std::string> takers(const std::string& key) {
  std::set<std::string> out;
  for (const auto& [name, entry] : RendererRegistry::instance().entries()) {
    if (name == "reference") continue;
    if (key == "sorter" ? entry.usesSorter() : findParam(entry.params, key) != nullptr) out.insert(name);
  }
  return out;
}

std::string owners(const std::set<std::string>& names) {
  return joinNames(std::vector<std::string>(names.begin(), names.end())) + "'s";
}

}  // namespace

RendererChoice chooseDefaultRenderer(const RendererOptions& options) {
  // Each explicit option that only some renderers take narrows the choice to them.
  std::vector<std::string> keys;
  if (!options.sorter.empty()) keys.push_back("sorter");
  for (const auto& [key, value] : options.params) keys.push_back(key);
  std::set<std::string> allowed;  // empty: no option narrowed it
  std::string because;
  for (const auto& key : keys) {
    const std::set<std::string> t = takers(key);
    if (t.empty()) continue;  // nobody takes it: create() names the option and the valid ones
    if (!allowed.empty()) {
      std::set<std::string> both;
      std::set_intersection(t.begin(), t.end(), allowed.begin(), allowed.end(), std::inserter(both, both.end()));
      if (both.empty())
        throw Error("--renderer auto: --" + key + " is " + owners(t) + ", but " + because +
                    "; name the renderer with --renderer");
      allowed = std::move(both);
    } else {
      allowed = t;
    }
    because += (because.empty() ? "--" : ", --") + key + " is " + owners(allowed);
  }
  if (allowed.size() == 1) return {*allowed.begin(), because};
  auto may = [&](const char* name) {
    return RendererRegistry::instance().entries().count(name) && (allowed.empty() || allowed.count(name));
  };

  const GlDevice gl = probeGlDevice(options.backend);
  const bool software = gl.software;
  const std::string& device = gl.words;
  if (software && may("raycast"))
    return {"raycast", device + ", a software rasterizer: raycast's CPU walk is the fastest exact renderer "
                                "there (bench/README.md, \"The default renderer\")"};
  if (may("hapt"))
    return {"hapt", device + (software ? ""
                                       : ": a GPU, which hapt draws on (raycast's GL compute walk has not been "
                                         "measured against it on a GPU)")};
  if (may("raycast")) return {"raycast", device};
  const auto names = RendererRegistry::instance().names();
  if (names.empty()) throw Error("--renderer auto: no renderer is registered");
  return {names.front(), "neither hapt nor raycast is registered"};
}

}  // namespace ptvr
