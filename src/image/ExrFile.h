#pragma once
// OpenEXR files through the OpenEXR library (GL-free). ImageIO.h says what is stored;
// this file says how.
#include <string>
#include <vector>

namespace ptvr::exr {

// 32-bit float RGBA (channels R, G, B, A, never HALF), ZIP-compressed, top row first.
// Throws Error naming `path` (the name given to the user; `file` is what is written).
void writeRgbaFloat(const std::string& file, int width, int height, const std::vector<float>& rgba,
                    const std::string& path);

// Its R, G, B and A channels as floats (a grey file's Y as R = G = B; a missing A is 1),
// top row first, 4 per pixel, over the data window.
struct Pixels {
  int width = 0, height = 0;
  std::vector<float> rgba;
};
Pixels read(const std::string& path);

}  // namespace ptvr::exr
