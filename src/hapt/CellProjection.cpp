#include "hapt/CellProjection.h"

#include <algorithm>
#include <chrono>

#include "gl/Bindings.h"
#include "gl/Debug.h"
#include "stages/GpuBuffer.h"

namespace ptvr {

namespace {

// The strip v0 v1 v2 v3 of a cell as the triangles (v0, v1, v2) and (v2, v1, v3).
constexpr std::uint32_t kCorner[6] = {0, 1, 2, 2, 1, 3};

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void CellProjection::reserve(std::size_t chunkCells, int stride) {
  if (chunkCells <= chunkCells_ && stride == stride_) return;
  const std::size_t bytes = chunkCells * std::size_t(stride) * sizeof(glm::vec4);
  for (int i = 0; i < 2; ++i)
    records_[i] = makeDynamicBuffer(nullptr, bytes, owner_.label + " cell records " + std::to_string(i));
  std::vector<std::uint32_t> indices(chunkCells * 6);
  for (std::size_t c = 0; c < chunkCells; ++c)
    for (int k = 0; k < 6; ++k) indices[6 * c + std::size_t(k)] = std::uint32_t(4 * c) + kCorner[k];
  indices_ = makeDynamicBuffer(indices.data(), indices.size() * sizeof(std::uint32_t), owner_.label + " corner indices");
  chunkCells_ = chunkCells;
  stride_ = stride;
}

double CellProjection::draw(const Pass& pass, const GLVertexArray& vao, const BufferLimits& limits) {
  if (pass.count == 0) return 0.0;
  const int stride = hapt::cellRecordStride(pass.iso, pass.normals);
  const std::size_t recordBytes = std::size_t(stride) * sizeof(glm::vec4);
  std::size_t chunk = std::min(pass.count, std::max<std::size_t>(1, pass.chunkCells));
  if (limits.maxShaderStorageBlockSize > 0)
    chunk = std::min(chunk, std::max<std::size_t>(1, limits.maxShaderStorageBlockSize / recordBytes));
  reserve(chunk, stride);

  double projecting = 0.0;
  const bool cpu = pass.path == HaptProjection::Cpu;
  if (cpu) {
    const auto start = std::chrono::steady_clock::now();
    hostOrder_.resize(pass.count);
    glGetNamedBufferSubData(pass.order, 0, GLsizeiptr(pass.count * sizeof(std::uint32_t)), hostOrder_.data());
    hostRecords_.resize(chunk * std::size_t(stride));
    projecting += secondsSince(start);
  }
  glBindVertexArray(vao.id());
  glVertexArrayElementBuffer(vao.id(), pass.indexed ? indices_.id() : 0);
  int slot = 0;
  for (std::size_t first = 0; first < pass.count; first += chunk, slot ^= 1) {
    const std::size_t n = std::min(chunk, pass.count - first);
    const GLuint records = records_[slot].id();
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboCellRecords, records);
    const auto start = std::chrono::steady_clock::now();
    if (cpu) {
      DebugGroup group("hapt: project (cpu)");
      hapt::projectCells(pass.mesh, std::span(hostOrder_).subspan(first, n), pass.view, hostRecords_.data());
      glNamedBufferSubData(records, 0, GLsizeiptr(n * recordBytes), hostRecords_.data());
    } else {
      DebugGroup group("hapt: project (compute)");
      pass.project->use();
      glProgramUniform1ui(pass.project->id(), pass.project->uniform("uFirst"), GLuint(first));
      glProgramUniform1ui(pass.project->id(), pass.project->uniform("uCount"), GLuint(n));
      glDispatchCompute(GLuint((n + 63) / 64), 1, 1);
      glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }
    projecting += secondsSince(start);
    DebugGroup group("hapt: draw cell records");
    pass.cells->use();
    if (pass.indexed) glDrawElements(GL_TRIANGLES, GLsizei(6 * n), GL_UNSIGNED_INT, nullptr);
    else glDrawArrays(GL_TRIANGLES, 0, GLsizei(6 * n));
    // the next chunk but one writes this buffer again: its reads come first
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  }
  glVertexArrayElementBuffer(vao.id(), 0);
  return projecting;
}

std::size_t CellProjection::bytes() const {
  return storageBytes(records_[0]) + storageBytes(records_[1]) + storageBytes(indices_);
}

}  // namespace ptvr
