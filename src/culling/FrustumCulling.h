#pragma once
// Frustum culling of blocks of cells, GL-free (stages/VisibleSet.h applies it per view).
// Cells are grouped once per mesh into spatially compact blocks (by the Morton order of
// their centroids), each with a bounding box; per view, a block whose box lies entirely
// outside one of the six clip planes is left out, cells and all, before the sort and the
// draw. A cell outside the view frustum contributes nothing: the draw clips every ray to
// [near, far] and to the viewport, so the image does not change, and zoomed-in views no
// longer pay the sort and the geometry stage for what is off screen.
//
// Per view: O(blocks) plane tests plus O(candidates) to filter the cells that empty-space
// culling kept. When every block is inside (the usual whole-mesh view) nothing is filtered
// and the candidate list is used as it is.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "core/Bounds.h"
#include "core/TetMesh.h"

namespace ptvr {

struct CellBlocks {
  std::vector<std::uint32_t> blockOf;  // per cell: its block
  std::vector<Bounds> boxes;           // per block, in the mesh's local (offset) coordinates
  std::size_t blockCount() const { return boxes.size(); }
};

// Groups the cells into blocks of `blockSize` consecutive cells in Morton order of their
// centroids. O(cells log cells); once per mesh.
CellBlocks buildCellBlocks(const TetMesh& mesh, std::size_t blockSize = 256);

// The clip volume −w ≤ x, y, z ≤ w of `localToClip` as six planes (n, d): a point p is on
// the inner side of a plane when n·p + d ≥ 0 (Gribb & Hartmann's extraction).
std::array<glm::dvec4, 6> clipPlanes(const glm::dmat4& localToClip);

// True when the box lies entirely on the outer side of at least one plane (conservative:
// a box that is outside the frustum only near a corner is kept).
bool boxOutsidePlanes(const Bounds& box, const std::array<glm::dvec4, 6>& planes);

struct FrustumSelection {
  std::vector<std::uint8_t> blockInside;  // per block, 1 when it may intersect the frustum
  std::size_t blocksOutside = 0;
};
FrustumSelection selectBlocks(const CellBlocks& blocks, const std::array<glm::dvec4, 6>& planes);

// The cells of `candidates` (cell ids; empty means all `cellCount` cells) whose block is
// inside, in the order given (all cells: increasing ids).
std::vector<std::uint32_t> cellsInFrustum(const CellBlocks& blocks, const FrustumSelection& selection,
                                          std::span<const std::uint32_t> candidates,
                                          std::size_t cellCount);

}  // namespace ptvr
