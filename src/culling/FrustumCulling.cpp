#include "culling/FrustumCulling.h"

#include <algorithm>
#include <numeric>

#include "core/Error.h"

namespace ptvr {

namespace {

// Spreads the low 10 bits of v to every third bit.
std::uint32_t spreadBits(std::uint32_t v) {
  v &= 0x3ffu;
  v = (v | (v << 16)) & 0x030000ffu;
  v = (v | (v << 8)) & 0x0300f00fu;
  v = (v | (v << 4)) & 0x030c30c3u;
  v = (v | (v << 2)) & 0x09249249u;
  return v;
}

}  // namespace

CellBlocks buildCellBlocks(const TetMesh& mesh, std::size_t blockSize) {
  if (blockSize == 0) throw Error("buildCellBlocks: the block size must be positive");
  const std::size_t n = mesh.cellCount();
  CellBlocks blocks;
  blocks.blockOf.assign(n, 0);
  if (n == 0) return blocks;
  // Morton codes of the centroids over the local bounding box, 10 bits per axis.
  Bounds local;
  for (const auto& p : mesh.positions) local.extend(glm::dvec3(p));
  const glm::dvec3 extent = glm::max(local.extent(), glm::dvec3(1e-30));
  std::vector<std::uint32_t> code(n);
  for (std::size_t c = 0; c < n; ++c) {
    glm::dvec3 centroid(0.0);
    for (std::uint32_t v : mesh.tets[c]) centroid += glm::dvec3(mesh.positions[v]);
    const glm::dvec3 u = glm::clamp((centroid * 0.25 - local.lo) / extent, 0.0, 1.0);
    code[c] = (spreadBits(std::uint32_t(u.x * 1023.0)) << 2) |
              (spreadBits(std::uint32_t(u.y * 1023.0)) << 1) | spreadBits(std::uint32_t(u.z * 1023.0));
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return code[a] < code[b]; });
  const std::size_t count = (n + blockSize - 1) / blockSize;
  blocks.boxes.assign(count, Bounds{});
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t c = order[i];
    const auto b = std::uint32_t(i / blockSize);
    blocks.blockOf[c] = b;
    for (std::uint32_t v : mesh.tets[c]) blocks.boxes[b].extend(glm::dvec3(mesh.positions[v]));
  }
  return blocks;
}

std::array<glm::dvec4, 6> clipPlanes(const glm::dmat4& m) {
  // Rows of the matrix (glm is column-major: m[column][row]).
  auto row = [&](int r) { return glm::dvec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
  const glm::dvec4 r0 = row(0), r1 = row(1), r2 = row(2), r3 = row(3);
  return {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2, r3 - r2};
}

bool boxOutsidePlanes(const Bounds& box, const std::array<glm::dvec4, 6>& planes) {
  if (box.empty()) return true;
  for (const auto& p : planes) {
    // The box corner farthest along the plane's normal: if even it is outside, all are.
    const glm::dvec3 corner(p.x >= 0 ? box.hi.x : box.lo.x, p.y >= 0 ? box.hi.y : box.lo.y,
                            p.z >= 0 ? box.hi.z : box.lo.z);
    if (p.x * corner.x + p.y * corner.y + p.z * corner.z + p.w < 0) return true;
  }
  return false;
}

FrustumSelection selectBlocks(const CellBlocks& blocks, const std::array<glm::dvec4, 6>& planes) {
  FrustumSelection s;
  s.blockInside.resize(blocks.blockCount());
  for (std::size_t b = 0; b < blocks.blockCount(); ++b) {
    const bool outside = boxOutsidePlanes(blocks.boxes[b], planes);
    s.blockInside[b] = outside ? 0 : 1;
    s.blocksOutside += outside ? 1 : 0;
  }
  return s;
}

std::vector<std::uint32_t> cellsInFrustum(const CellBlocks& blocks, const FrustumSelection& selection,
                                          std::span<const std::uint32_t> candidates,
                                          std::size_t cellCount) {
  if (blocks.blockOf.size() != cellCount || selection.blockInside.size() != blocks.blockCount())
    throw Error("cellsInFrustum: the blocks were built for " + std::to_string(blocks.blockOf.size()) +
                " cells, the mesh has " + std::to_string(cellCount));
  std::vector<std::uint32_t> out;
  auto keep = [&](std::uint32_t c) {
    if (c >= cellCount) throw Error("cellsInFrustum: cell " + std::to_string(c) + " of " + std::to_string(cellCount));
    if (selection.blockInside[blocks.blockOf[c]]) out.push_back(c);
  };
  if (candidates.empty()) {
    out.reserve(cellCount);
    for (std::uint32_t c = 0; c < cellCount; ++c) keep(c);
  } else {
    out.reserve(candidates.size());
    for (std::uint32_t c : candidates) keep(c);
  }
  return out;
}

}  // namespace ptvr
