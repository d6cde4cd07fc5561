#include "bench/Modes.h"

#include <sstream>

#include "core/Error.h"
#include "core/Glob.h"
#include "sort/Sorter.h"

namespace ptvr::bench {

namespace {

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

RendererModes rendererModes(const std::string& renderer) {
  // What the renderer declared at registration (RendererRegistry::Entry); an unknown
  // renderer is measured once, with its defaults.
  const auto& entries = RendererRegistry::instance().entries();
  const auto it = entries.find(renderer);
  if (it == entries.end()) return {false, {}};
  return {it->second.usesSorter(), it->second.params};
}

std::vector<BenchMode> benchModes(const std::string& renderer, const RendererOptions& base) {
  BenchMode seed{renderer, renderer, base};
  seed.options.sorter.clear();
  seed.options.params.clear();
  if (renderer == "reference") return {seed};
  const RendererModes offered = rendererModes(renderer);
  std::vector<BenchMode> modes{seed};
  if (offered.usesSorter) {
    std::vector<BenchMode> next;
    for (const auto& m : modes)
      for (const auto& s : sorterNames()) {
        BenchMode b = m;
        b.name += "/" + s;
        b.options.sorter = s;
        next.push_back(b);
      }
    modes = std::move(next);
  }
  for (const auto& p : offered.params) {
    std::vector<BenchMode> next;
    for (const auto& m : modes)
      for (const auto& v : p.values) {
        BenchMode b = m;
        b.name += "/" + p.key + "=" + v;
        b.options.params[p.key] = v;
        next.push_back(b);
      }
    modes = std::move(next);
  }
  return modes;
}

std::vector<BenchMode> allBenchModes(const RendererOptions& base) {
  std::vector<BenchMode> out;
  for (const auto& name : RendererRegistry::instance().names()) {
    if (name == "reference") continue;
    for (auto& m : benchModes(name, base)) out.push_back(std::move(m));
  }
  return out;
}

BenchMode defaultMode(const RendererOptions& base) {
  RendererOptions given = base;
  given.sorter.clear();
  given.params.clear();
  const RendererChoice choice = RendererRegistry::instance().choose(given);
  const auto& entry = RendererRegistry::instance().entry(choice.renderer);
  for (BenchMode m : benchModes(choice.renderer, base)) {
    bool isDefault = !entry.usesSorter() || m.options.sorter == entry.defaultSorter;
    for (const auto& p : entry.params) isDefault = isDefault && m.options.params[p.key] == p.defaultValue;
    if (!isDefault) continue;
    m.name = kDefaultModePrefix + m.name;
    return m;
  }
  throw Error("--modes default: renderer '" + choice.renderer + "' has no mode with its declared defaults");
}

bool matchesPattern(const std::string& name, const std::string& pattern) {
  const auto items = splitCommas(pattern);
  if (items.empty()) return true;
  for (const auto& p : items)
    if (globMatch(p, name)) return true;
  return false;
}

std::vector<BenchMode> selectModes(const std::string& pattern, const RendererOptions& base) {
  std::vector<BenchMode> out;
  for (const auto& item : splitCommas(pattern)) {
    if (item == "reference") out.push_back(benchModes("reference", base).front());
    if (item == "default") out.push_back(defaultMode(base));
  }
  const auto all = allBenchModes(base);
  for (const auto& m : all)
    if (matchesPattern(m.name, pattern)) out.push_back(m);
  if (out.empty() && !splitCommas(pattern).empty()) {
    std::string valid;
    for (const auto& m : all) valid += "\n  " + m.name;
    throw Error("--modes: '" + pattern + "' matches no mode; modes:" +
                (valid.empty() ? std::string(" (none registered besides reference)") : valid) +
                "\n  reference (the reference itself, as a check)\n  default (what a plain `ptvr render` draws with)");
  }
  return out;
}

}  // namespace ptvr::bench
