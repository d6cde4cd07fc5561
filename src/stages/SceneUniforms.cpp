#include "stages/SceneUniforms.h"

#include <algorithm>
#include <string>

#include <glm/vec4.hpp>

#include "core/Error.h"
#include "render/Counters.h"
#include "stages/GpuBuffer.h"

namespace ptvr {

std::vector<IsoSurface> sortedIsoSurfaces(const std::vector<IsoSurface>& surfaces) {
  std::vector<IsoSurface> sorted = surfaces;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const IsoSurface& a, const IsoSurface& b) { return a.value < b.value; });
  return sorted;
}

std::vector<float> isoValues(std::span<const IsoSurface> sorted) {
  std::vector<float> values(sorted.size());
  for (std::size_t i = 0; i < sorted.size(); ++i) values[i] = float(sorted[i].value);
  return values;
}

int SceneUniforms::uploadTransferFunction(const TransferFunction& tf, const BufferLimits& limits) {
  std::vector<TransferFunction::Node> nodes = tf.nodes();
  if (nodes.empty()) nodes.push_back({0.0, glm::dvec3(0.0), 0.0});
  const int nodeCount = int(nodes.size());
  const std::size_t bytes = std::size_t(nodeCount) * 2 * sizeof(glm::vec4);
  const std::size_t maxBlock = limits.maxUniformBlockSize;
  if (bytes > maxBlock)
    throw Error(owner_.renderer + "::render: the transfer function has " + std::to_string(nodes.size()) +
                " nodes; this GL allows " + std::to_string(maxBlock / 32));
  std::vector<glm::vec4> block(std::size_t(nodeCount) * 2, glm::vec4(0.f));
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    block[i] = glm::vec4(float(nodes[i].x), float(nodes[i].opacity / tf.unitDistance()), 0.f, 0.f);
    block[std::size_t(nodeCount) + i] = glm::vec4(glm::vec3(nodes[i].rgb), 0.f);
  }
  const GLBuffer& buffer = transfer_.get(bytes, [&] {
    return makeDynamicBuffer(nullptr, bytes, owner_.label + " transfer function");
  });
  glNamedBufferSubData(buffer.id(), 0, GLsizeiptr(bytes), block.data());
  return nodeCount;
}

void SceneUniforms::uploadIsoSurfaces(std::span<const IsoSurface> sorted, const BufferLimits& limits,
                                      FrameStats& stats) {
  if (!sorted.empty()) {
    const std::size_t bytes = sorted.size() * 2 * sizeof(glm::vec4);
    const std::size_t maxBlock = limits.maxUniformBlockSize;
    if (bytes > maxBlock)
      throw Error(owner_.renderer + "::render: --iso: " + std::to_string(sorted.size()) +
                  " iso-surfaces; this GL allows " + std::to_string(maxBlock / 32));
    std::vector<glm::vec4> block(sorted.size() * 2, glm::vec4(0.f));
    for (std::size_t i = 0; i < sorted.size(); ++i) {
      block[i] = glm::vec4(float(sorted[i].value), 0.f, 0.f, 0.f);
      block[sorted.size() + i] = glm::vec4(glm::vec3(sorted[i].color), float(sorted[i].opacity));
    }
    const GLBuffer& buffer = iso_.get(bytes, [&] {
      return makeDynamicBuffer(nullptr, bytes, owner_.label + " iso-surfaces");
    });
    glNamedBufferSubData(buffer.id(), 0, GLsizeiptr(bytes), block.data());
  }
  stats.setCounter(counter::kIsoSurfaces, double(sorted.size()));
}

std::size_t SceneUniforms::bytes() const {
  return (transfer_.has() ? storageBytes(transfer_.value()) : 0) +
         (iso_.has() ? storageBytes(iso_.value()) : 0);
}

}  // namespace ptvr
