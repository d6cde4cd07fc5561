#include "gl/BufferLimits.h"

#include "gl/GL.h"

namespace ptvr {

BufferLimits queryBufferLimits() {
  BufferLimits limits;
  GLint64 v = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &v);
  limits.maxShaderStorageBlockSize = v > 0 ? std::size_t(v) : 0;
  v = 0;
  glGetInteger64v(GL_MAX_TEXTURE_BUFFER_SIZE, &v);
  limits.maxTextureBufferSize = v > 0 ? std::size_t(v) : 0;
  v = 0;
  glGetInteger64v(GL_MAX_UNIFORM_BLOCK_SIZE, &v);
  limits.maxUniformBlockSize = v > 0 ? std::size_t(v) : 0;
  checkGLError("queryBufferLimits");
  return limits;
}

}  // namespace ptvr
