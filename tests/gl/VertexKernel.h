#pragma once
// Runs a GLSL function on a table of inputs, for the tests that check a shader against
// its C++ mirror: the current program's vertex stage runs once per item (GL_POINTS,
// rasterisation off), reads `inputs` from the SSBO at binding::ssboScratch and writes
// `outputsPerItem` vec4s per item to the SSBO at binding::ssboKeys, which is read back.
// The kernel may be a shader written in the test source (inlineShaderReader).
#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "gl/Bindings.h"
#include "gl/FloatFramebuffer.h"
#include "gl/GL.h"
#include "gl/Handles.h"
#include "gl/ShaderSource.h"

namespace ptvr::test {

// The shader files as Program::build reads them, plus `name` served from `text`.
inline ShaderFileReader inlineShaderReader(std::string name, std::string text) {
  return [name = std::move(name), text = std::move(text),
          files = defaultShaderFileReader()](const std::string& n) -> std::optional<std::string> {
    if (n == name) return text;
    return files(n);
  };
}

template <class In>
std::vector<glm::vec4> runVertexKernel(const std::vector<In>& inputs, std::size_t items,
                                       std::size_t outputsPerItem = 1) {
  GLBuffer in = GLBuffer::create(), out = GLBuffer::create();
  glNamedBufferStorage(in.id(), GLsizeiptr(inputs.size() * sizeof(In)), inputs.data(), 0);
  const std::size_t outBytes = items * outputsPerItem * sizeof(glm::vec4);
  glNamedBufferStorage(out.id(), GLsizeiptr(outBytes), nullptr, GL_DYNAMIC_STORAGE_BIT);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboScratch, in.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboKeys, out.id());
  // headless contexts have no default framebuffer: draw calls need one bound
  FloatFramebuffer fbo(1, 1);
  fbo.bind();
  GLVertexArray vao = GLVertexArray::create();
  glBindVertexArray(vao.id());
  glEnable(GL_RASTERIZER_DISCARD);
  glDrawArrays(GL_POINTS, 0, GLsizei(items));
  glDisable(GL_RASTERIZER_DISCARD);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<glm::vec4> result(items * outputsPerItem);
  glGetNamedBufferSubData(out.id(), 0, GLsizeiptr(outBytes), result.data());
  return result;
}

}  // namespace ptvr::test
