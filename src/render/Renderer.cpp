#include "render/Renderer.h"

#include "render/BrickedRenderer.h"

#include "core/Error.h"
#include "core/JoinNames.h"

namespace ptvr {

RendererRegistry& RendererRegistry::instance() {
  static RendererRegistry registry;
  return registry;
}

void RendererRegistry::add(const std::string& name, std::string description, Factory factory,
                           std::string defaultSorter, RendererParams params) {
  checkDeclaration(name, params);
  entries_[name] =
      Entry{std::move(description), std::move(factory), std::move(defaultSorter), std::move(params)};
}

RendererChoice RendererRegistry::choose(const RendererOptions& options) const {
  if (chooser_) return chooser_(options);
  for (const char* preferred : {"hapt", "reference"})
    if (entries_.count(preferred)) return {preferred, "the first registered of hapt, reference"};
  if (entries_.empty()) throw Error("--renderer auto: no renderer is registered");
  return {entries_.begin()->first, "the only kind registered"};
}

const RendererRegistry::Entry& RendererRegistry::entry(const std::string& name) const {
  auto it = entries_.find(name);
  if (it == entries_.end()) {
    throw Error("--renderer: unknown renderer '" + name + "'; valid: " + joinNames(names()));
  }
  return it->second;
}

std::unique_ptr<Renderer> RendererRegistry::create(const std::string& name,
                                                   const RendererOptions& options) const {
  const Entry& e = entry(name);
  // Here rather than in each factory, so that no renderer can drop a parameter it was
  // given without a word.
  checkParams(name, e.params, options.params);
  if (!options.bricks.given()) return e.factory(options);
  const bricks::Budget budget = bricks::makeBudget(options.bricks);  // option errors first
  RendererOptions each = options;
  each.bricks = {};
  return std::make_unique<BrickedRenderer>(
      name, [factory = e.factory, each] { return factory(each); }, budget,
      bricks::PartitionOptions{options.progress, options.threads});
}

std::vector<std::string> RendererRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [n, e] : entries_) out.push_back(n);
  return out;
}

}  // namespace ptvr
