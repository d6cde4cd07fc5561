#include "sort/gl/GlSorters.h"

#include "sort/DepthKeys.h"
#include "sort/SorterRegistry.h"
#include "sort/gl/BitonicSorter.h"

namespace ptvr {

void registerGlSorters() {
  registerSorter(
      {"bitonic",
       "bitonic sort of depth keys in GL compute shaders, order left on the GPU (approximate)",
       [](const SorterOptions& o) {
         return std::make_unique<BitonicSorter>(parseDepthKeyKind(o.key),
                                                BitonicOptions{defaultBitonicVariant()});
       },
       [](const SorterOptions& o) {
         return std::make_unique<BitonicSorter>(
             parseDepthKeyKind(o.key),
             BitonicOptions{.variant = defaultBitonicVariant(), .readback = false});
       }});
}

}  // namespace ptvr
