#pragma once
// The walk of RayWalk.h across a packet of 8 rays in SIMD lanes: one lane per ray, each in
// its own cell, stepped together. The step (gather the new vertex, three edge tests, pick
// the exit face, its point's t and scalar, carry the face on) is one kernel over all
// lanes (raycast/PacketLanes.h: xsimd on AVX2 with hardware gathers where the CPU has
// it, SSE2 otherwise); the rest — integrating the segment where the
// cell is visible, boundary exits and re-entries, early termination — runs per lane. A
// lane whose ray is done takes the next ray of the tile at once, so lanes stay busy
// however long each ray walks. Volume only: scenes with iso-surfaces take RayWalk::trace.
// The same arithmetic as RayWalk::trace (no contraction), so the same image bit for bit.
#include <cstddef>

#include <glm/vec4.hpp>

#include "raycast/RayWalk.h"

namespace ptvr::raycast {

// Which step kernel (PacketLanes.h); Best: AVX2 where the CPU has it, else SSE2.
enum class PacketKernel { Best, Avx2, Sse2, OmpSimd };

// False for meshes too large for the kernels' 32-bit gathers (kMaxPacketCells).
bool packetsFit(const WalkMesh& mesh);

// Traces rays[0..count) into out[0..count) (premultiplied RGBA). Thread-safe.
void tracePacketed(const RayWalk& walk, const WalkRay* rays, std::size_t count, glm::vec4* out,
                   WalkCounters& counters, PacketKernel kernel = PacketKernel::Best);

}  // namespace ptvr::raycast
