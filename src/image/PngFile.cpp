#include "image/PngFile.h"

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

#include <png.h>

#include "core/Error.h"

namespace ptvr::png {
namespace {

// libpng reports errors through a callback that must not return: it records the message
// and longjmps back to the setjmp in the calling function. Nothing with a destructor is
// created between that setjmp and the libpng calls it guards.
struct ErrorSink {
  char message[256] = "";
};

void onError(png_structp png, png_const_charp msg) {
  auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", msg ? msg : "libpng error");
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}  // e.g. unknown chunks: not the user's concern

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

std::string reason(const std::string& what) { return what + (errno ? std::string(": ") + std::strerror(errno) : ""); }

// Returns false (with sink.message set) if libpng failed.
bool writeRows(std::FILE* f, int width, int height, const std::uint8_t* rgb, ErrorSink& sink) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, onError, onWarning);
  if (!png) return std::snprintf(sink.message, sizeof sink.message, "out of memory"), false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  // Level 6 of zlib's 9 (libpng's default): the size gains beyond it cost more time than
  // a renderer's output is worth.
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, rgb + std::size_t(y) * std::size_t(width) * 3);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

struct Header {
  png_uint_32 width = 0, height = 0;
  int channels = 0, depth = 0;
};

// Reads the whole image into `bytes` (rows of channels x depth/8 bytes, 16-bit samples
// big-endian as PNG stores them). Returns false (with sink.message set) if libpng failed.
bool readRows(std::FILE* f, Header& h, std::vector<png_byte>& bytes, std::vector<png_bytep>& rows,
              ErrorSink& sink) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink, onError, onWarning);
  if (!png) return std::snprintf(sink.message, sizeof sink.message, "out of memory"), false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, f);
  png_read_info(png, info);
  png_set_expand(png);  // palette to RGB, grey below 8 bits to 8, tRNS to alpha
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  h.width = png_get_image_width(png, info);
  h.height = png_get_image_height(png, info);
  h.channels = png_get_channels(png, info);
  h.depth = png_get_bit_depth(png, info);
  const std::size_t stride = png_get_rowbytes(png, info);
  bytes.resize(stride * h.height);  // libpng caps each side at 1,000,000 pixels
  rows.resize(h.height);
  for (png_uint_32 y = 0; y < h.height; ++y) rows[y] = bytes.data() + std::size_t(y) * stride;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

void writeRgb8(const std::string& file, int width, int height, const std::vector<std::uint8_t>& rgb,
               const std::string& path) {
  errno = 0;
  File f(std::fopen(file.c_str(), "wb"));
  if (!f) throw Error("writeImage: " + path + ": " + reason("cannot open " + file + " for writing"));
  ErrorSink sink;
  if (!writeRows(f.get(), width, height, rgb.data(), sink)) throw Error("writeImage: " + path + ": " + sink.message);
  errno = 0;
  if (std::fflush(f.get()) != 0 || std::ferror(f.get()))
    throw Error("writeImage: " + path + ": " + reason("cannot write " + file));
  std::FILE* raw = f.release();
  if (std::fclose(raw) != 0) throw Error("writeImage: " + path + ": " + reason("cannot write " + file));
}

Pixels read(const std::string& path) {
  errno = 0;
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) throw Error("readImage: " + path + ": " + reason("cannot open"));
  Header h;
  std::vector<png_byte> bytes;
  std::vector<png_bytep> rows;
  ErrorSink sink;
  if (!readRows(f.get(), h, bytes, rows, sink)) throw Error("readImage: " + path + ": " + sink.message);
  if (h.width < 1 || h.height < 1 || h.channels < 1 || h.channels > 4)
    throw Error("readImage: " + path + ": no pixels");
  Pixels p;
  p.width = int(h.width);
  p.height = int(h.height);
  p.channels = h.channels;
  const std::size_t n = std::size_t(h.width) * h.height * std::size_t(h.channels);
  p.values.resize(n);
  if (h.depth == 16) {
    for (std::size_t i = 0; i < n; ++i) p.values[i] = float((bytes[2 * i] << 8) | bytes[2 * i + 1]) / 65535.f;
  } else {
    for (std::size_t i = 0; i < n; ++i) p.values[i] = float(bytes[i]) / 255.f;
  }
  return p;
}

}  // namespace ptvr::png
