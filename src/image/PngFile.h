#pragma once
// PNG files through libpng (GL-free). ImageIO.h says what is stored; this file says how.
#include <cstdint>
#include <string>
#include <vector>

namespace ptvr::png {

// 8-bit RGB rows, top row first. Throws Error naming `path` (the name given to the user,
// which may differ from `file`, the temporary actually written) and libpng's message.
void writeRgb8(const std::string& file, int width, int height, const std::vector<std::uint8_t>& rgb,
               const std::string& path);

// Any PNG (palette, grey, grey+alpha, RGB, RGBA; 1 to 16 bits): its pixels as floats
// value / max, top row first, `channels` per pixel (1 to 4, as stored after expanding
// palettes and low bit depths).
struct Pixels {
  int width = 0, height = 0, channels = 0;
  std::vector<float> values;
};
Pixels read(const std::string& path);

}  // namespace ptvr::png
