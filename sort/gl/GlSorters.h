#pragma once
// The sorters that run in GL compute shaders (ptvr_sort_gl), added by name to the one
// sorter registry (sort/SorterRegistry.h) beside the CPU sorters of ptvr_sort.
namespace ptvr {

// Registers "bitonic" (sort/gl/BitonicSorter.h). Front ends call it at start-up, next to
// registerBuiltinRenderers(); calling it again is harmless. Creating a GL sorter needs no
// context; its prepare() and sort() do (Sorter::needsGL()).
void registerGlSorters();

}  // namespace ptvr
