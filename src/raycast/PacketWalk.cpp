#include "raycast/PacketWalk.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "raycast/PacketLanes.h"

namespace ptvr::raycast {

namespace {

// Per lane: the ray it traces, its entries, and what it has composited.
struct LaneRay {
  std::size_t index = 0;  // into the caller's rays
  std::vector<Entry> hits;
  std::size_t nextHit = 0;
  float reached = -std::numeric_limits<float>::infinity();
  std::size_t steps = 0;  // in the current walk
  bool first = true, active = false;
  FloatAccumulator acc;
};

class Packet {
public:
  Packet(const RayWalk& walk, const WalkRay* rays, std::size_t count, glm::vec4* out,
         WalkCounters& counters, StepKernel step)
      : walk_(walk), rays_(rays), count_(count), out_(out), counters_(counters), step_(step) {}

  void run() {
    for (int l = 0; l < kLanes; ++l) {
      lanes_.cell[l] = lanes_.fin[l] = 0;
      refill(l);
    }
    const auto& mesh = walk_.mesh();
    while (std::any_of(ray_, ray_ + kLanes, [](const LaneRay& r) { return r.active; })) {
      step_(lanes_, mesh.cells.data(), mesh.vertices.data());
      for (int l = 0; l < kLanes; ++l)
        if (ray_[l].active) afterStep(l);
    }
  }

private:
  // Puts the next ray that enters the mesh into lane l (rays that do not are written as
  // they are found); leaves the lane inactive when the rays are used up.
  void refill(int l) {
    LaneRay& r = ray_[l];
    r.active = false;
    while (nextRay_ < count_) {
      r.index = nextRay_++;
      const WalkRay& ray = rays_[r.index];
      ++counters_.rays;
      r.acc = FloatAccumulator{};
      r.first = true;
      r.reached = -std::numeric_limits<float>::infinity();
      r.hits.clear();
      r.nextHit = 0;
      if (!walk_.drawsNothing() && ray.tFar > ray.tNear)
        walk_.entries().entering(ray.o, ray.d, ray.tFar, r.hits);
      if (startNextWalk(l)) return;
      finish(l);
    }
  }

  // Starts the walk from the next entry beyond what the ray reached; false when none.
  bool startNextWalk(int l) {
    LaneRay& r = ray_[l];
    const WalkRay& ray = rays_[r.index];
    while (r.nextHit < r.hits.size()) {
      const Entry& entry = r.hits[r.nextHit++];
      if (entry.t > ray.tFar) break;
      if (entry.t < r.reached - RayWalk::kEntryTolerance) continue;
      ++counters_.entries;
      if (!r.first) ++counters_.reentries;
      r.first = false;
      const WalkStart start = walk_.begin(entry, ray);
      Lanes& L = lanes_;
      L.ox[l] = ray.o.x;
      L.oy[l] = ray.o.y;
      L.oz[l] = ray.o.z;
      L.dx[l] = ray.d.x;
      L.dy[l] = ray.d.y;
      L.dz[l] = ray.d.z;
      for (int k = 0; k < 3; ++k) {
        L.id[k][l] = start.face.ids[k];
        L.qx[k][l] = start.face.q[k].x;
        L.qy[k][l] = start.face.q[k].y;
        L.qz[k][l] = start.face.q[k].z;
        L.s[k][l] = start.face.s[k];
        L.t[k][l] = start.face.t[k];
        L.e[k][l] = start.face.e[k];
      }
      L.cell[l] = start.cell;
      L.fin[l] = start.fin;
      L.t0[l] = start.t0;
      L.s0[l] = start.s0;
      r.steps = 0;
      r.active = true;
      return true;
    }
    return false;
  }

  void finish(int l) {
    const LaneRay& r = ray_[l];
    counters_.pieces += r.acc.pieces;
    out_[r.index] = glm::vec4(r.acc.rgb, r.acc.alpha());
  }

  void afterStep(int l) {
    LaneRay& r = ray_[l];
    const Lanes& L = lanes_;
    const WalkRay& ray = rays_[r.index];
    ++counters_.steps;
    counters_.fallbacks += L.fallback[l];
    const float t1 = L.t0[l];
    if (walk_.visible()[L.segCell[l]])
      walk_.integrateVolume(L.segT0[l], t1, L.segS0[l], L.s0[l], ray, r.acc);
    else
      ++counters_.transparentSteps;
    const bool opaque = walk_.opaque(r.acc, ray);
    const bool limit = ++r.steps >= walk_.maxSteps();
    const bool ends = L.next[l] == kNoCell || !(t1 < ray.tFar) || opaque;
    if (!ends && !limit) return;
    // The walk ends: the ray goes on from the next entry, or is done.
    if (!ends) ++counters_.stepLimits;
    r.reached = std::max(r.reached, t1);
    if (opaque) ++counters_.terminated;
    if (!opaque && r.reached < ray.tFar && startNextWalk(l)) return;
    finish(l);
    refill(l);
  }

  const RayWalk& walk_;
  const WalkRay* rays_;
  std::size_t count_;
  glm::vec4* out_;
  WalkCounters& counters_;
  StepKernel step_;
  std::size_t nextRay_ = 0;
  Lanes lanes_{};
  LaneRay ray_[kLanes];
};

}  // namespace

bool avx2Available() { return __builtin_cpu_supports("avx2"); }

StepKernel stepKernel(PacketKernel kernel) {
  switch (kernel) {
    case PacketKernel::OmpSimd: return stepLanesOmpSimd;
    case PacketKernel::Sse2: return stepLanesSse2;
    case PacketKernel::Avx2: return avx2Available() ? stepLanesAvx2 : stepLanesSse2;
    case PacketKernel::Best: break;
  }
  return avx2Available() ? stepLanesAvx2 : stepLanesSse2;
}

bool packetsFit(const WalkMesh& mesh) {
  return mesh.cells.size() < kMaxPacketCells && mesh.vertices.size() < kMaxPacketVertices;
}

void tracePacketed(const RayWalk& walk, const WalkRay* rays, std::size_t count, glm::vec4* out,
                   WalkCounters& counters, PacketKernel kernel) {
  Packet(walk, rays, count, out, counters, stepKernel(kernel)).run();
}

}  // namespace ptvr::raycast
