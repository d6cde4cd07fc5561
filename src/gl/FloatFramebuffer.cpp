#include "gl/FloatFramebuffer.h"

#include <cstring>

#include "core/Error.h"

namespace ptvr {

const char* floatFormatName(FloatFormat format) {
  return format == FloatFormat::RGBA32F ? "RGBA32F" : "RGBA16F";
}

FloatFramebuffer::FloatFramebuffer(int width, int height, FloatFormat format)
    : width_(width), height_(height), format_(format) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  if (width < 1 || height < 1 || width > maxSize || height > maxSize)
    throw Error("FloatFramebuffer: size " + std::to_string(width) + "x" + std::to_string(height) +
                " is outside 1.." + std::to_string(maxSize));
  color_ = GLTexture::create(GL_TEXTURE_2D);
  glTextureStorage2D(color_.id(), 1, format == FloatFormat::RGBA32F ? GL_RGBA32F : GL_RGBA16F,
                     width, height);
  glTextureParameteri(color_.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(color_.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  fbo_ = GLFramebuffer::create();
  glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT0, color_.id(), 0);
  glNamedFramebufferDrawBuffer(fbo_.id(), GL_COLOR_ATTACHMENT0);
  glNamedFramebufferReadBuffer(fbo_.id(), GL_COLOR_ATTACHMENT0);
  GLenum status = glCheckNamedFramebufferStatus(fbo_.id(), GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw Error(std::string("FloatFramebuffer: ") + floatFormatName(format) +
                " framebuffer incomplete (status " + std::to_string(status) + ")");
}

void FloatFramebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, width_, height_);
}

void FloatFramebuffer::clear(glm::vec4 rgba) const {
  const float c[4] = {rgba.r, rgba.g, rgba.b, rgba.a};
  glClearNamedFramebufferfv(fbo_.id(), GL_COLOR, 0, c);
}

ImageRGBA FloatFramebuffer::readback() const { return readback(PixelRect::whole(width_, height_)); }

ImageRGBA FloatFramebuffer::readback(const PixelRect& region) const {
  ImageRGBA img(width_, height_);
  const PixelRect r = region.clampedTo(width_, height_);
  if (r.empty()) return img;
  const int w = r.x1 - r.x0, h = r.y1 - r.y0;
  GLint previous = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  std::vector<float> raw(std::size_t(w) * std::size_t(h) * 4);
  // GL's row 0 is the bottom one; ImageRGBA's is the top.
  glReadnPixels(r.x0, height_ - r.y1, w, h, GL_RGBA, GL_FLOAT, GLsizei(raw.size() * sizeof(float)), raw.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(previous));
  const std::size_t row = std::size_t(w) * 4;
  for (int y = 0; y < h; ++y)
    std::memcpy(img.at(r.x0, r.y0 + y), &raw[std::size_t(h - 1 - y) * row], row * sizeof(float));
  return img;
}

}  // namespace ptvr
