#pragma once
// A framebuffer object with one float colour attachment (a texture, so later passes can
// sample it), w x h. Readback gives a premultiplied ImageRGBA with row 0 at the top.
#include <glm/vec4.hpp>

#include "core/Image.h"
#include "gl/Handles.h"

namespace ptvr {

enum class FloatFormat { RGBA32F, RGBA16F };

const char* floatFormatName(FloatFormat format);  // "RGBA32F" / "RGBA16F"

class FloatFramebuffer {
public:
  FloatFramebuffer(int width, int height, FloatFormat format = FloatFormat::RGBA32F);

  // Binds as GL_FRAMEBUFFER (draw and read) and sets the viewport to the whole image.
  void bind() const;
  // Clears the colour attachment to `rgba` (no binding needed, DSA).
  void clear(glm::vec4 rgba) const;
  // Reads the attachment back (waits for the GPU), flipping GL's bottom-up rows.
  ImageRGBA readback() const;
  // The same image with only `rect`'s pixels read (row 0 at the top); the others are 0. A
  // brick's frame reads the pixels its box covers (Scene::region).
  ImageRGBA readback(const PixelRect& rect) const;

  int width() const { return width_; }
  int height() const { return height_; }
  FloatFormat format() const { return format_; }
  GLuint id() const { return fbo_.id(); }
  GLuint colorTexture() const { return color_.id(); }

private:
  int width_, height_;
  FloatFormat format_;
  GLTexture color_;
  GLFramebuffer fbo_;
};

}  // namespace ptvr
