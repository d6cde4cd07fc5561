#pragma once
// Image files: PNG through libpng (image/PngFile.h), EXR through OpenEXR
// (image/ExrFile.h). GL-free.
//   .png  8-bit RGB: the premultiplied image composited over `background`
//         (out = rgb + (1 - alpha) * background), values written as the framebuffer holds
//         them (no sRGB encoding), clamped to [0, 1] and rounded to nearest.
//   .exr  32-bit float RGBA, premultiplied, linear (never HALF).
// Writes are atomic: "<path>.tmp-<pid>.<ext>" is written, then renamed onto `path`; on
// failure the temporary is removed and Error names the path and the library's message.
#include <string>

#include <glm/vec3.hpp>

#include "core/Image.h"

namespace ptvr {

void writeImage(const ImageRGBA& img, const std::string& path, glm::vec3 background = {0, 0, 0});

// PNG (any 1- to 16-bit kind): values / max, alpha 1 unless the file has alpha.
// EXR: as stored. Grey files are replicated to RGB. The file's first bytes pick the format.
ImageRGBA readImage(const std::string& path);

// The 8-bit value writeImage stores for a channel value v: round(clamp(v, 0, 1) * 255).
unsigned char quantize8(float v);

}  // namespace ptvr
