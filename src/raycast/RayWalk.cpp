#include "raycast/RayWalk.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <glm/geometric.hpp>

namespace ptvr::raycast {

RayWalk::RayWalk(const WalkMesh& mesh, const BoundaryEntries& entries, const FloatTransfer& tf,
                 const std::vector<std::uint8_t>& visible, const std::vector<glm::vec3>& gradients,
                 WalkSettings settings)
    : mesh_(mesh), entries_(entries), tf_(tf), visible_(visible), gradients_(gradients),
      settings_(std::move(settings)) {
  std::stable_sort(settings_.surfaces.begin(), settings_.surfaces.end(),
                   [](const IsoSurface& a, const IsoSurface& b) { return a.value < b.value; });
  for (const auto& s : settings_.surfaces) isoValues_.push_back(float(s.value));
  maxSteps_ = mesh.cells.size() + 64;
  drawVolume_ = settings_.volume && !tf.empty();
}

WalkRay RayWalk::toWalk(const Ray& ray) const {
  const double inv = 1.0 / mesh_.radius;
  const glm::dvec3 origin = (ray.origin - mesh_.centre) * inv;
  const double shift = -glm::dot(origin, ray.direction);
  const glm::dvec3 o = origin + shift * ray.direction;
  return {glm::vec3(o), glm::vec3(ray.direction), float(ray.tNear * inv - shift),
          float(ray.tFar * inv - shift), settings_.maxOpacity};
}

glm::vec4 RayWalk::trace(const WalkRay& ray, WalkCounters& counters) const {
  ++counters.rays;
  FloatAccumulator acc;
  if ((!drawVolume_ && isoValues_.empty()) || !(ray.tFar > ray.tNear)) return glm::vec4(0.f);
  thread_local std::vector<Entry> hits;
  entries_.entering(ray.o, ray.d, ray.tFar, hits);
  float reached = -std::numeric_limits<float>::infinity();
  bool first = true;
  for (const Entry& entry : hits) {
    if (entry.t > ray.tFar) break;
    if (entry.t < reached - kEntryTolerance) continue;  // inside what a walk already crossed
    ++counters.entries;
    if (!first) ++counters.reentries;
    first = false;
    reached = std::max(reached, walk(entry, ray, acc, counters));
    if (opaque(acc, ray)) {
      ++counters.terminated;
      break;
    }
    if (!(reached < ray.tFar)) break;
  }
  counters.pieces += acc.pieces;
  return {acc.rgb, acc.alpha()};
}

WalkStart RayWalk::begin(const Entry& entry, const WalkRay& ray) const {
  const glm::vec3 o = ray.o, d = ray.d;
  const auto& tri = mesh_.boundary[std::size_t(entry.triangle)];
  WalkStart start;
  WalkFace& f = start.face;
  for (int k = 0; k < 3; ++k) {
    f.ids[k] = tri.v[std::size_t(k)];
    const glm::vec4 v = mesh_.vertices[f.ids[k]];
    f.q[k] = glm::vec3(v) - o;
    f.s[k] = v.w;
    f.t[k] = glm::dot(d, f.q[k]);
  }
  for (int k = 0; k < 3; ++k) f.e[k] = edgeValue(d, f.q[k], f.q[(k + 1) % 3]);
  // The entry point from the same edge tests: vertex k's weight is the opposite edge's.
  const float w0 = std::max(0.f, -f.e[1]), w1 = std::max(0.f, -f.e[2]), w2 = std::max(0.f, -f.e[0]);
  const float w = w0 + w1 + w2;
  start.t0 = w > 0.f ? (w0 * f.t[0] + w1 * f.t[1] + w2 * f.t[2]) / w : entry.t;
  start.s0 = w > 0.f ? (w0 * f.s[0] + w1 * f.s[1] + w2 * f.s[2]) / w : (f.s[0] + f.s[1] + f.s[2]) / 3.f;
  start.cell = tri.cell;
  start.fin = tri.face;
  return start;
}

float RayWalk::walk(const Entry& entry, const WalkRay& ray, FloatAccumulator& acc,
                    WalkCounters& counters) const {
  const glm::vec3 o = ray.o, d = ray.d;
  WalkStart start = begin(entry, ray);
  State st = start.face;
  float t0 = start.t0, s0 = start.s0;
  std::uint32_t cell = start.cell;
  std::uint32_t fin = start.fin;
  for (std::size_t step = 0; step < maxSteps_; ++step) {
    const WalkMesh::Cell& record = mesh_.cells[cell];
    const glm::uvec4 cv = record.vertices;
    const std::uint32_t V = cv[int(fin)];
    const glm::vec4 pv = mesh_.vertices[V];
    const glm::vec3 qv = glm::vec3(pv) - o;
    const float tv = glm::dot(d, qv);
    float v[3];
    bool p[3];
    for (int k = 0; k < 3; ++k) {
      v[k] = edgeValue(d, qv, st.q[k]);  // V → ids[k]
      p[k] = !positive(v[k], V, st.ids[k]);  // V → ids[k] negative
    }
    // Exit through (ids[k], ids[k+1], V) when V → ids[k] is negative and V → ids[k+1] not
    // (the face's three edges ids[k] → ids[k+1], ids[k+1] → V, V → ids[k] all negative).
    int k = -1;
    for (int j = 0; j < 3; ++j)
      if (p[j] && !p[(j + 1) % 3]) k = j;
    if (k < 0) {
      // Only for flat cells or a ray through V: the face whose worst test is least wrong.
      ++counters.fallbacks;
      float m[3];
      for (int j = 0; j < 3; ++j) m[j] = std::min({-st.e[j], v[(j + 1) % 3], -v[j]});
      k = 0;  // the first of the largest (also when they are NaN)
      if (m[1] > m[k]) k = 1;
      if (m[2] > m[k]) k = 2;
    }
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    // The exit face (ids[k], ids[k1], V): edges ids[k] → ids[k1], ids[k1] → V, V → ids[k].
    const float eOut[3] = {st.e[k], -v[k1], v[k]};
    const std::uint32_t idOut[3] = {st.ids[k], st.ids[k1], V};
    float wOut[3] = {std::max(0.f, -eOut[1]), std::max(0.f, -eOut[2]),
                     std::max(0.f, -eOut[0])};
    const float w = wOut[0] + wOut[1] + wOut[2];
    float t1 = t0, s1 = s0;
    if (w > 0.f) {
      const float inv = 1.f / w;
      for (float& x : wOut) x *= inv;
      t1 = wOut[0] * st.t[k] + wOut[1] * st.t[k1] + wOut[2] * tv;
      s1 = wOut[0] * st.s[k] + wOut[1] * st.s[k1] + wOut[2] * pv.w;
    } else {
      wOut[0] = wOut[1] = wOut[2] = 1.f / 3.f;
    }
    t1 = std::max(t1, t0);
    ++counters.steps;
    if (visible_[cell])
      integrate(st, cell, t0, t1, s0, s1, wOut, idOut, ray, acc, counters);
    else
      ++counters.transparentSteps;
    // The slot of the vertex opposite the exit face gives the neighbour across it.
    const std::uint32_t opposite = st.ids[k2];
    const int slot = cv.x == opposite ? 0 : cv.y == opposite ? 1 : cv.z == opposite ? 2 : 3;
    const std::uint32_t nw = record.next[slot];
    if (nw == kNoCell || !(t1 < ray.tFar) || opaque(acc, ray)) return t1;
    // Carry the exit face into the next cell.
    State next;
    const int from[2] = {k, k1};
    for (int j = 0; j < 2; ++j) {
      next.ids[j] = st.ids[from[j]];
      next.q[j] = st.q[from[j]];
      next.s[j] = st.s[from[j]];
      next.t[j] = st.t[from[j]];
    }
    next.ids[2] = V;
    next.q[2] = qv;
    next.s[2] = pv.w;
    next.t[2] = tv;
    for (int j = 0; j < 3; ++j) next.e[j] = eOut[j];
    st = next;
    cell = nw >> 2;
    fin = nw & 3u;
    t0 = t1;
    s0 = s1;
  }
  ++counters.stepLimits;
  return t0;
}

void RayWalk::integrate(const State& st, std::uint32_t cell, float t0, float t1, float s0, float s1,
                        const float wOut[3], const std::uint32_t idOut[3], const WalkRay& ray,
                        FloatAccumulator& acc, WalkCounters& counters) const {
  (void)cell;
  const float ta = std::max(t0, ray.tNear), tb = std::min(t1, ray.tFar);
  if (!(tb >= ta)) return;
  if (crossesSurface(s0, s1)) {
    crossSurfaces(st, t0, t1, s0, s1, wOut, idOut, ray, acc, counters);
    return;
  }
  integrateVolume(t0, t1, s0, s1, ray, acc);
}

void RayWalk::integrateVolume(float t0, float t1, float s0, float s1, const WalkRay& ray,
                              FloatAccumulator& acc) const {
  const float ta = std::max(t0, ray.tNear), tb = std::min(t1, ray.tFar);
  if (!drawVolume_ || !(tb > ta)) return;
  const float len = t1 - t0;
  const float sa = ta > t0 ? s0 + (s1 - s0) * ((ta - t0) / len) : s0;
  const float sb = tb < t1 ? s0 + (s1 - s0) * ((tb - t0) / len) : s1;
  tf_.integrate((tb - ta) * lengthScale(), sa, sb, acc);
}

bool RayWalk::crossesSurface(float s0, float s1) const {
  if (isoValues_.empty()) return false;
  const float lo = std::min(s0, s1), hi = std::max(s0, s1);
  const auto first = std::lower_bound(isoValues_.begin(), isoValues_.end(), lo);
  return first != isoValues_.end() && *first < hi;
}

void RayWalk::crossSurfaces(const State& st, float t0, float t1, float s0, float s1,
                            const float wOut[3], const std::uint32_t idOut[3], const WalkRay& ray,
                            FloatAccumulator& acc, WalkCounters& counters) const {
  // Every value v with min ≤ v < max (core/IsoSurface.h), in the order the ray meets them.
  const float lo = std::min(s0, s1), hi = std::max(s0, s1);
  const std::size_t first = std::size_t(
      std::lower_bound(isoValues_.begin(), isoValues_.end(), lo) - isoValues_.begin());
  const std::size_t last = std::size_t(
      std::lower_bound(isoValues_.begin(), isoValues_.end(), hi) - isoValues_.begin());
  std::pair<float, std::size_t> hits[16];
  std::size_t n = 0;
  const float invS = 1.f / (s1 - s0);
  for (std::size_t i = first; i < last && n < 16; ++i) hits[n++] = {(isoValues_[i] - s0) * invS, i};
  // In the order the ray meets them; equal values in the order of travel through the
  // sorted list (descending: last first), as hapt.frag and shaders/raycast_walk.comp.
  const bool ascending = s1 > s0;
  std::sort(hits, hits + n, [ascending](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : (ascending ? a.second < b.second : a.second > b.second);
  });
  // Barycentric weights of the entry point (opposite edges) for the gradient.
  float wIn[3] = {std::max(0.f, -st.e[1]), std::max(0.f, -st.e[2]),
                  std::max(0.f, -st.e[0])};
  const float wi = wIn[0] + wIn[1] + wIn[2];
  for (float& x : wIn) x = wi > 0.f ? x / wi : 1.f / 3.f;
  const float len = t1 - t0;
  const float ta = std::max(t0, ray.tNear), tb = std::min(t1, ray.tFar);
  auto scalarAt = [&](float t) { return len > 0.f ? s0 + (s1 - s0) * ((t - t0) / len) : s0; };
  float tPrev = ta, sPrev = scalarAt(ta);
  for (std::size_t h = 0; h < n; ++h) {
    const auto [u, i] = hits[h];
    const float t = t0 + u * len;
    if (t < ray.tNear) continue;
    if (t > ray.tFar) break;
    const float value = isoValues_[i];
    if (drawVolume_ && t > tPrev) tf_.integrate((t - tPrev) * lengthScale(), sPrev, value, acc);
    tPrev = std::max(tPrev, t);
    sPrev = value;
    glm::dvec3 gradient(0.0);
    if (!gradients_.empty())
      for (int k = 0; k < 3; ++k)
        gradient += double(1.f - u) * double(wIn[k]) * glm::dvec3(gradients_[st.ids[k]]) +
                    double(u) * double(wOut[k]) * glm::dvec3(gradients_[idOut[k]]);
    const glm::dvec3 toEye = -glm::dvec3(ray.d);
    const glm::dvec3 p = mesh_.centre + mesh_.radius * glm::dvec3(ray.o + t * ray.d);
    const glm::dvec3 toLight = settings_.light.headlight ? toEye : settings_.lightLocal - p;
    acc.add(glm::vec4(shadeIsoSurface(settings_.surfaces[i], settings_.light, gradient, toEye, toLight)));
    ++counters.isoHits;
    if (opaque(acc, ray)) return;
  }
  if (drawVolume_ && tb > tPrev) tf_.integrate((tb - tPrev) * lengthScale(), sPrev, scalarAt(tb), acc);
}

}  // namespace ptvr::raycast
