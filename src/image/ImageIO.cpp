#include "image/ImageIO.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <system_error>
#include <vector>

#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include "core/Error.h"
#include "core/TempFileGuard.h"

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

void writeWithOiio(const std::string& file, const OIIO::ImageSpec& spec, const void* data,
                   const std::string& path) {
  auto out = OIIO::ImageOutput::create(file);
  if (!out) throw Error("writeImage: " + path + ": " + OIIO::geterror());
  if (!out->open(file, spec) || !out->write_image(spec.format, data) || !out->close()) {
    std::string msg = out->geterror();
    throw Error("writeImage: " + path + ": " + (msg.empty() ? OIIO::geterror() : msg));
  }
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
  // Keep the extension last so that OIIO picks the format from the temporary's name.
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid()) + ext;
  const TempFileGuard guard(tmp);  // a signal while writing removes the temporary
  try {
    if (ext == ".png") {
      std::vector<unsigned char> rgb(std::size_t(img.width) * std::size_t(img.height) * 3);
      for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i) {
        const float* p = &img.pixels[i * 4];
        const float keep = 1.f - p[3];
        for (int c = 0; c < 3; ++c) rgb[i * 3 + std::size_t(c)] = quantize8(p[c] + keep * background[c]);
      }
      OIIO::ImageSpec spec(img.width, img.height, 3, OIIO::TypeDesc::UINT8);
      writeWithOiio(tmp, spec, rgb.data(), path);
    } else {
      OIIO::ImageSpec spec(img.width, img.height, 4, OIIO::TypeDesc::FLOAT);
      spec.alpha_channel = 3;
      writeWithOiio(tmp, spec, img.pixels.data(), path);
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

ImageRGBA readImage(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw Error("readImage: " + path + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  const int nc = spec.nchannels;
  if (nc < 1 || spec.width < 1 || spec.height < 1)
    throw Error("readImage: " + path + ": no pixels");
  std::vector<float> raw(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(nc));
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, raw.data()))
    throw Error("readImage: " + path + ": " + in->geterror());
  in->close();

  ImageRGBA img(spec.width, spec.height);
  const bool grey = nc < 3;
  const int alpha = spec.alpha_channel >= 0 ? spec.alpha_channel : (nc == 4 || nc == 2 ? nc - 1 : -1);
  for (std::size_t i = 0, n = std::size_t(spec.width) * std::size_t(spec.height); i < n; ++i) {
    const float* s = &raw[i * std::size_t(nc)];
    float* d = &img.pixels[i * 4];
    for (int c = 0; c < 3; ++c) d[c] = grey ? s[0] : s[c];
    d[3] = alpha >= 0 ? s[alpha] : 1.f;
  }
  return img;
}

}  // namespace ptvr
