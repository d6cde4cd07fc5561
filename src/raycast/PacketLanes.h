#pragma once
// The state of a packet's lanes (raycast/PacketWalk.h), one aligned array per quantity
// (structure of arrays), and the step kernels that advance every lane by one cell.
#include <cstddef>
#include <cstdint>

#include <glm/vec4.hpp>

#include "raycast/WalkMesh.h"

namespace ptvr::raycast {

inline constexpr int kLanes = 8;

struct alignas(64) Lanes {
  // the ray
  alignas(32) float ox[kLanes], oy[kLanes], oz[kLanes], dx[kLanes], dy[kLanes], dz[kLanes];
  // the face it entered the current cell by (RayWalk.h's WalkFace)
  alignas(32) std::uint32_t id[3][kLanes];
  alignas(32) float qx[3][kLanes], qy[3][kLanes], qz[3][kLanes], s[3][kLanes], t[3][kLanes], e[3][kLanes];
  alignas(32) std::uint32_t cell[kLanes], fin[kLanes];
  alignas(32) float t0[kLanes], s0[kLanes];
  // what the last step found: the segment [segT0, t0] (scalar segS0 → s0) through segCell,
  // the neighbour word across its exit face, whether the exit test needed the fallback
  alignas(32) std::uint32_t segCell[kLanes], next[kLanes], fallback[kLanes];
  alignas(32) float segT0[kLanes], segS0[kLanes];
};

// The packet kernels index cells and vertices with 32-bit gathers (cell · 8 and vertex · 4
// words): meshes past these take one ray at a time.
inline constexpr std::size_t kMaxPacketCells = std::size_t(1) << 28;
inline constexpr std::size_t kMaxPacketVertices = std::size_t(1) << 29;

using StepKernel = void (*)(Lanes&, const WalkMesh::Cell*, const glm::vec4*);

// One step of every lane (inactive lanes step through a valid cell and are ignored), the
// arithmetic of RayWalk::walk operation for operation:
//   stepLanesOmpSimd   a loop over the lanes under `#pragma omp simd` (GCC 12 does not
//                      vectorize it: "control flow in loop"; the lanes run interleaved)
//   stepLanesSse2      xsimd, SSE2 (any x86-64), two batches of 4
//   stepLanesAvx2      xsimd, AVX2 with hardware gathers, one batch of 8 (only where
//                      the CPU has AVX2: avx2Available())
void stepLanesOmpSimd(Lanes& lanes, const WalkMesh::Cell* cells, const glm::vec4* vertices);
void stepLanesSse2(Lanes& lanes, const WalkMesh::Cell* cells, const glm::vec4* vertices);
void stepLanesAvx2(Lanes& lanes, const WalkMesh::Cell* cells, const glm::vec4* vertices);
bool avx2Available();

}  // namespace ptvr::raycast
