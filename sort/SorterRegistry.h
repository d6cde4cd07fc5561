#pragma once
// The sorters by name. createSorter / sorterNames (Sorter.h) read this one list; front
// ends may also list the one-line descriptions in --help.
//
// The CPU sorters of ptvr_sort (mpvonc, radix, std) are in the list from the start. The
// GL sorters (bitonic) live in ptvr_sort_gl, so that ptvr_sort builds without GL; they
// join the same list when a front end calls registerGlSorters() (sort/gl/GlSorters.h),
// explicitly, as registerBuiltinRenderers() does for the renderers, so that static-library
// linking cannot silently drop a registration.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sort/Sorter.h"

namespace ptvr {

struct SorterEntry {
  std::string name;
  std::string description;  // one line: what the order guarantees
  std::function<std::unique_ptr<Sorter>(const SorterOptions&)> create;
  // The same sorter with its order left on the GPU only (onGpu() true, no readback), for
  // renderers that draw from glOrderBuffer(); empty for sorters whose order is on the CPU.
  std::function<std::unique_ptr<Sorter>(const SorterOptions&)> createGpuResident = {};
};

// Every registered sorter, alphabetical by name.
const std::vector<SorterEntry>& sorterRegistry();

// Adds a sorter to the list (alphabetical), or replaces the one of the same name, so
// registering twice is harmless. Call it at start-up, before any thread reads the list.
void registerSorter(SorterEntry entry);

// As createSorter (same names, same errors), but a sorter that can leave its order on the
// GPU (bitonic) is created so that it does: SortResult::order stays empty and the order
// is only in glOrderBuffer(). Other sorters are exactly what createSorter gives.
std::unique_ptr<Sorter> createGpuResidentSorter(const std::string& name,
                                                const SorterOptions& options = {});

}  // namespace ptvr
