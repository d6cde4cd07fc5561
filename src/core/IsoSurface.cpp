#include "core/IsoSurface.h"

namespace ptvr {

glm::dvec3 isoPaletteColor(std::size_t i) {
  // Light, distinct hues that read well over the shipped colour maps.
  static const glm::dvec3 kPalette[] = {{0.95, 0.95, 0.95}, {1.0, 0.65, 0.2}, {0.35, 0.75, 1.0},
                                        {0.55, 0.9, 0.4},   {0.95, 0.45, 0.7}, {0.95, 0.9, 0.35}};
  return kPalette[i % (sizeof(kPalette) / sizeof(kPalette[0]))];
}

}  // namespace ptvr
