#include "core/ImageComposite.h"

#include <string>

#include "core/Error.h"

namespace ptvr {

void compositeBehind(ImageRGBA& acc, const ImageRGBA& behind, PixelRect rect) {
  if (acc.width != behind.width || acc.height != behind.height)
    throw Error("compositeBehind: images of " + std::to_string(acc.width) + "x" + std::to_string(acc.height) +
                " and " + std::to_string(behind.width) + "x" + std::to_string(behind.height) + " pixels");
  const PixelRect r = rect.clampedTo(acc.width, acc.height);
  if (r.empty()) return;
#pragma omp parallel for schedule(static) if (std::size_t(r.y1 - r.y0) * std::size_t(r.x1 - r.x0) > 65536)
  for (int y = r.y0; y < r.y1; ++y) {
    float* a = acc.at(r.x0, y);
    const float* b = behind.at(r.x0, y);
    for (int x = 0; x < r.x1 - r.x0; ++x, a += 4, b += 4) {
      const float keep = 1.f - a[3];
      for (int k = 0; k < 4; ++k) a[k] += keep * b[k];
    }
  }
}

bool allOpaque(const ImageRGBA& acc, PixelRect rect, float alpha) {
  const PixelRect r = rect.clampedTo(acc.width, acc.height);
  for (int y = r.y0; y < r.y1; ++y) {
    const float* a = acc.at(r.x0, y);
    for (int x = r.x0; x < r.x1; ++x, a += 4)
      if (a[3] < alpha) return false;
  }
  return true;
}

}  // namespace ptvr
