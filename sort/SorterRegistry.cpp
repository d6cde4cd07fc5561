#include "sort/SorterRegistry.h"

#include <algorithm>

#include "core/Error.h"
#include "core/JoinNames.h"
#include "sort/DepthKeys.h"
#include "sort/MpvoncSorter.h"
#include "sort/RadixSorter.h"
#include "sort/StdSorter.h"

namespace ptvr {

namespace {

// The CPU sorters, alphabetical; the GL ones are added by registerGlSorters().
std::vector<SorterEntry>& registry() {
  static std::vector<SorterEntry> entries{
      {"mpvonc",
       "Williams' MPVONC topological sort of face orientations; exact on convex acyclic meshes",
       [](const SorterOptions& o) {
         return std::make_unique<MpvoncSorter>(parseDepthKeyKind(o.key));
       }},
      {"radix", "parallel LSD radix sort of depth keys (approximate)",
       [](const SorterOptions& o) {
         return std::make_unique<RadixSorter>(parseDepthKeyKind(o.key));
       }},
      {"std", "std::sort of depth keys, the baseline (approximate)",
       [](const SorterOptions& o) {
         return std::make_unique<StdSorter>(parseDepthKeyKind(o.key));
       }},
  };
  return entries;
}

}  // namespace

const std::vector<SorterEntry>& sorterRegistry() { return registry(); }

void registerSorter(SorterEntry entry) {
  auto& entries = registry();
  const auto at = std::lower_bound(entries.begin(), entries.end(), entry.name,
                                   [](const SorterEntry& e, const std::string& n) { return e.name < n; });
  if (at != entries.end() && at->name == entry.name)
    *at = std::move(entry);
  else
    entries.insert(at, std::move(entry));
}

std::vector<std::string> sorterNames() {
  std::vector<std::string> names;
  for (const auto& e : sorterRegistry()) names.push_back(e.name);
  return names;
}

std::unique_ptr<Sorter> createSorter(const std::string& name, const SorterOptions& options) {
  for (const auto& e : sorterRegistry())
    if (e.name == name) return e.create(options);
  throw Error("--sorter: unknown sorter '" + name + "'; valid: " + joinNames(sorterNames()));
}

std::unique_ptr<Sorter> createGpuResidentSorter(const std::string& name,
                                                const SorterOptions& options) {
  for (const auto& e : sorterRegistry())
    if (e.name == name && e.createGpuResident) return e.createGpuResident(options);
  return createSorter(name, options);
}

}  // namespace ptvr
