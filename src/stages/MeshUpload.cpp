#include "stages/MeshUpload.h"

#include <algorithm>
#include <vector>

#include <glm/vec4.hpp>

#include "render/Counters.h"
#include "stages/GpuBuffer.h"

namespace ptvr {

void MeshUpload::checkFits(const TetMesh& mesh, const BufferLimits& limits) const {
  const std::string at = owner_.where(mesh);
  const std::size_t nv = mesh.vertexCount(), nc = mesh.cellCount();
  const std::size_t ssbo = limits.maxShaderStorageBlockSize;
  checkBufferFits(at + ": the positions buffer (" + std::to_string(nv) + " vertices x 16 bytes)",
                  bufferBytes(nv, 16), ssbo);
  checkBufferFits(at + ": the tetrahedra buffer (" + std::to_string(nc) + " cells x 16 bytes)",
                  bufferBytes(nc, 16), ssbo);
}

MeshUpload::Buffers MeshUpload::uploadMesh(const TetMesh& mesh, std::size_t array) const {
  Buffers b;
  std::vector<glm::vec4> positions(mesh.vertexCount());
  for (std::size_t v = 0; v < positions.size(); ++v) positions[v] = glm::vec4(mesh.positions[v], 1.f);
  b.positions = makeDynamicBuffer(positions.data(), positions.size() * sizeof(glm::vec4),
                                  owner_.label + " positions");
  const auto& values = mesh.arrays[array].values;
  for (int k = 0; k < 2; ++k)
    b.scalars[k] = makeDynamicBuffer(k == 0 ? values.data() : nullptr, values.size() * sizeof(float),
                                     owner_.label + " scalars " + std::to_string(k));
  static_assert(sizeof(Tet) == 16, "tets are uploaded as uvec4");
  b.cells = makeDynamicBuffer(mesh.tets.data(), mesh.tets.size() * sizeof(Tet), owner_.label + " tets");
  return b;
}

void MeshUpload::update(const TetMesh& mesh, std::size_t array, const BufferLimits& limits,
                        FrameStats& stats) {
  const auto& values = mesh.arrays[array].values;
  const std::uint64_t revision = mesh.arrays[array].revision;
  std::size_t scalarBytes = 0;
  const ArrayKey key = arrayKey(mesh, array);
  if (buffers_.stale(key)) {
    checkFits(mesh, limits);
    buffers_.get(key, [&] { return uploadMesh(mesh, array); });
    slot_ = 0;
    revision_ = revision;
    scalarBytes = values.size() * sizeof(float);
  } else if (revision_ != revision) {
    slot_ ^= 1;
    glNamedBufferSubData(buffers_.value().scalars[slot_].id(), 0,
                         GLsizeiptr(values.size() * sizeof(float)), values.data());
    revision_ = revision;
    scalarBytes = values.size() * sizeof(float);
  }
  stats.setCounter(counter::kScalarBytesUploaded, double(scalarBytes));
}

void MeshUpload::updateGradients(const TetMesh& mesh, std::size_t array, bool wanted,
                                 const BufferLimits& limits, FrameStats& stats) {
  std::size_t gradientBytes = 0;
  const ValuesKey key = valuesKey(mesh, array);
  if (wanted && (!gradients_ || gradientKey_.stale(key))) {
    const std::vector<glm::vec3>& g = mesh.vertexGradients(array);
    std::vector<glm::vec4> padded(g.size());
    for (std::size_t v = 0; v < g.size(); ++v) padded[v] = glm::vec4(g[v], 0.f);
    gradientBytes = padded.size() * sizeof(glm::vec4);
    // Same size (a new time step): in place; else a new buffer, checked first.
    if (gradients_ && storageBytes(gradients_) == std::max<std::size_t>(gradientBytes, 16)) {
      glNamedBufferSubData(gradients_.id(), 0, GLsizeiptr(gradientBytes), padded.data());
    } else {
      checkBufferFits(owner_.renderer + ": " + mesh.sourcePath + ": the gradient buffer (" +
                          std::to_string(mesh.vertexCount()) + " vertices x 16 bytes)",
                      gradientBytes, limits.maxShaderStorageBlockSize);
      gradients_ = makeDynamicBuffer(padded.data(), gradientBytes, owner_.label + " gradients");
    }
    gradientKey_.store(key, {});
  }
  stats.setCounter(counter::kGradientBytesUploaded, double(gradientBytes));
}

std::size_t MeshUpload::bytes() const {
  std::size_t total = storageBytes(gradients_);
  if (buffers_.has()) {
    const Buffers& b = buffers_.value();
    total += storageBytes(b.positions) + storageBytes(b.scalars[0]) + storageBytes(b.scalars[1]) +
             storageBytes(b.cells);
  }
  return total;
}

}  // namespace ptvr
