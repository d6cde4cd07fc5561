#pragma once
// A float RGBA image with premultiplied alpha, row 0 at the top (as written to files).
#include <algorithm>
#include <cstddef>
#include <vector>

#include <glm/vec4.hpp>

namespace ptvr {

struct ImageRGBA {
  int width = 0, height = 0;
  std::vector<float> pixels;  // width*height*4, premultiplied RGBA

  ImageRGBA() = default;
  ImageRGBA(int w, int h) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h) * 4, 0.f) {}
  float* at(int x, int y) { return &pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4]; }
  const float* at(int x, int y) const {
    return &pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
  }
};

// Pixels [x0, x1) × [y0, y1), row 0 at the top.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  static PixelRect whole(int width, int height) { return {0, 0, width, height}; }
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  PixelRect clampedTo(int width, int height) const {
    return {std::clamp(x0, 0, width), std::clamp(y0, 0, height), std::clamp(x1, 0, width),
            std::clamp(y1, 0, height)};
  }
};

}  // namespace ptvr
