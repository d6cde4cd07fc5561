#include "image/ImageIO.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <cstdint>
#include <system_error>
#include <vector>

#include <unistd.h>

#include "core/Error.h"
#include "core/TempFileGuard.h"
#include "image/ExrFile.h"
#include "image/PngFile.h"

namespace ptvr {

unsigned char quantize8(float v) {
  // NaN -> 0: a NaN in a framebuffer must not become a random byte.
  float c = std::isnan(v) ? 0.f : std::clamp(v, 0.f, 1.f);
  return static_cast<unsigned char>(std::lround(c * 255.f));
}

namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace

void writeImage(const ImageRGBA& img, const std::string& path, glm::vec3 background) {
  const std::string ext = lowerExtension(path);
  if (ext != ".png" && ext != ".exr")
    throw Error("writeImage: " + path + ": unknown image extension '" + ext +
                "'; valid: .png, .exr");
  if (img.width < 1 || img.height < 1 ||
      img.pixels.size() != std::size_t(img.width) * std::size_t(img.height) * 4)
    throw Error("writeImage: " + path + ": image is empty or its pixel count does not match " +
                std::to_string(img.width) + "x" + std::to_string(img.height));
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid()) + ext;
  const TempFileGuard guard(tmp);  // a signal while writing removes the temporary
  try {
    if (ext == ".png") {
      std::vector<std::uint8_t> rgb(std::size_t(img.width) * std::size_t(img.height) * 3);
      for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i) {
        const float* p = &img.pixels[i * 4];
        const float keep = 1.f - p[3];
        for (int c = 0; c < 3; ++c) rgb[i * 3 + std::size_t(c)] = quantize8(p[c] + keep * background[c]);
      }
      png::writeRgb8(tmp, img.width, img.height, rgb, path);
    } else {
      exr::writeRgbaFloat(tmp, img.width, img.height, img.pixels, path);
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw Error("writeImage: " + path + ": cannot rename " + tmp + ": " + ec.message());
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
}

namespace {

// The format from the file's first bytes (its magic number), not its name.
enum class Kind { png, exr, unknown };
Kind sniff(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error("readImage: " + path + ": cannot open: " + std::strerror(errno));
  unsigned char m[4] = {0, 0, 0, 0};
  f.read(reinterpret_cast<char*>(m), 4);
  if (m[0] == 0x89 && m[1] == 'P' && m[2] == 'N' && m[3] == 'G') return Kind::png;
  if (m[0] == 0x76 && m[1] == 0x2f && m[2] == 0x31 && m[3] == 0x01) return Kind::exr;
  return Kind::unknown;
}

}  // namespace

ImageRGBA readImage(const std::string& path) {
  const Kind kind = sniff(path);
  if (kind == Kind::exr) {
    exr::Pixels e = exr::read(path);
    ImageRGBA img(e.width, e.height);
    img.pixels = std::move(e.rgba);
    return img;
  }
  if (kind != Kind::png) throw Error("readImage: " + path + ": neither a PNG nor an OpenEXR file");
  const png::Pixels p = png::read(path);
  ImageRGBA img(p.width, p.height);
  const int nc = p.channels;
  const bool grey = nc < 3;
  const int alpha = nc == 4 || nc == 2 ? nc - 1 : -1;
  for (std::size_t i = 0, n = std::size_t(p.width) * std::size_t(p.height); i < n; ++i) {
    const float* s = &p.values[i * std::size_t(nc)];
    float* d = &img.pixels[i * 4];
    for (int c = 0; c < 3; ++c) d[c] = grey ? s[0] : s[c];
    d[3] = alpha >= 0 ? s[alpha] : 1.f;
  }
  return img;
}

}  // namespace ptvr
