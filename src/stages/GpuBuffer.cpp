#include "stages/GpuBuffer.h"

#include <algorithm>

#include "gl/Debug.h"

namespace ptvr {

GLBuffer makeDynamicBuffer(const void* data, std::size_t bytes, const std::string& label) {
  GLBuffer b = GLBuffer::create();
  glNamedBufferStorage(b.id(), GLsizeiptr(std::max<std::size_t>(bytes, 16)), nullptr,
                       GL_DYNAMIC_STORAGE_BIT);
  if (bytes > 0) glNamedBufferSubData(b.id(), 0, GLsizeiptr(bytes), data);
  labelObject(GL_BUFFER, b.id(), label);
  return b;
}

std::size_t storageBytes(const GLBuffer& buffer) {
  if (!buffer) return 0;
  GLint64 size = 0;
  glGetNamedBufferParameteri64v(buffer.id(), GL_BUFFER_SIZE, &size);
  return std::size_t(size);
}

}  // namespace ptvr
