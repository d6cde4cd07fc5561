#include <algorithm>

#include "raycast/PacketLanes.h"

namespace ptvr::raycast {

__attribute__((target_clones("avx2", "default")))
void stepLanesOmpSimd(Lanes& L, const WalkMesh::Cell* cells, const glm::vec4* vertices) {
  const auto* cellWords = reinterpret_cast<const std::uint32_t*>(cells);
  const auto* vertexFloats = reinterpret_cast<const float*>(vertices);
#pragma omp simd
  for (int l = 0; l < kLanes; ++l) {
    const std::uint32_t c = L.cell[l];
    const std::uint32_t* rec = cellWords + std::size_t(c) * 8;
    const std::uint32_t c0 = rec[0], c1 = rec[1], c2 = rec[2];
    const std::uint32_t V = rec[L.fin[l]];
    const float* pv = vertexFloats + std::size_t(V) * 4;
    const float qvx = pv[0] - L.ox[l], qvy = pv[1] - L.oy[l], qvz = pv[2] - L.oz[l], sv = pv[3];
    const float dx = L.dx[l], dy = L.dy[l], dz = L.dz[l];
    const float tv = dx * qvx + dy * qvy + dz * qvz;
    // edgeValue(d, qv, q[k]) for k = 0, 1, 2, spelled out for the vectorizer: the same
    // operations in the same order
    const float ax = L.qx[0][l], ay = L.qy[0][l], az = L.qz[0][l];
    const float bx = L.qx[1][l], by = L.qy[1][l], bz = L.qz[1][l];
    const float cx_ = L.qx[2][l], cy_ = L.qy[2][l], cz_ = L.qz[2][l];
    const float v0 = dx * (qvy * az - qvz * ay) + dy * (qvz * ax - qvx * az) + dz * (qvx * ay - qvy * ax);
    const float v1 = dx * (qvy * bz - qvz * by) + dy * (qvz * bx - qvx * bz) + dz * (qvx * by - qvy * bx);
    const float v2 = dx * (qvy * cz_ - qvz * cy_) + dy * (qvz * cx_ - qvx * cz_) + dz * (qvx * cy_ - qvy * cx_);
    const std::uint32_t i0 = L.id[0][l], i1 = L.id[1][l], i2 = L.id[2][l];
    // RayWalk.h's positive() negated, with bitwise operators (no short-circuit branches)
    const int p0 = ((v0 > 0.f) | ((v0 == 0.f) & (V < i0))) ^ 1;
    const int p1 = ((v1 > 0.f) | ((v1 == 0.f) & (V < i1))) ^ 1;
    const int p2 = ((v2 > 0.f) | ((v2 == 0.f) & (V < i2))) ^ 1;
    const int x0 = p0 & (p1 ^ 1), x1 = p1 & (p2 ^ 1), x2 = p2 & (p0 ^ 1);
    const float ea = L.e[0][l], eb = L.e[1][l], ec = L.e[2][l];
    // the fallback's choice, computed always (a select, not a branch)
    const float m0 = std::min(std::min(-ea, v1), -v0);
    const float m1 = std::min(std::min(-eb, v2), -v1);
    const float m2 = std::min(std::min(-ec, v0), -v2);
    const int kf = ((m1 > m0) ^ 1) & ((m2 > m0) ^ 1) ? 0 : (m1 > m0) & ((m2 > m1) ^ 1) ? 1 : 2;
    const int k = x0 ? 0 : x1 ? 1 : x2 ? 2 : kf;
    const std::uint32_t fallback = std::uint32_t((x0 | x1 | x2) ^ 1);
    const bool k0 = k == 0, k1_ = k == 1;
    // the exit face (id[k], id[k1], V) and the vertex opposite it, id[k2]
    const float vk = k0 ? v0 : k1_ ? v1 : v2;
    const float vk1 = k0 ? v1 : k1_ ? v2 : v0;
    const float e0 = k0 ? ea : k1_ ? eb : ec, e1 = -vk1, e2 = vk;
    float w0 = std::max(0.f, -e1), w1 = std::max(0.f, -e2), w2 = std::max(0.f, -e0);
    const float w = w0 + w1 + w2;
    const float ta = L.t[0][l], tb = L.t[1][l], tc = L.t[2][l];
    const float sa = L.s[0][l], sb = L.s[1][l], sc = L.s[2][l];
    const float tk = k0 ? ta : k1_ ? tb : tc, tk1 = k0 ? tb : k1_ ? tc : ta;
    const float sk = k0 ? sa : k1_ ? sb : sc, sk1 = k0 ? sb : k1_ ? sc : sa;
    const float inv = 1.f / (w > 0.f ? w : 1.f);
    w0 *= inv;
    w1 *= inv;
    w2 *= inv;
    const float t0 = L.t0[l], s0 = L.s0[l];
    float t1 = w > 0.f ? w0 * tk + w1 * tk1 + w2 * tv : t0;
    const float s1 = w > 0.f ? w0 * sk + w1 * sk1 + w2 * sv : s0;
    t1 = std::max(t1, t0);
    const std::uint32_t opposite = k0 ? i2 : k1_ ? i0 : i1;
    const std::uint32_t slot = c0 == opposite ? 0u : c1 == opposite ? 1u : c2 == opposite ? 2u : 3u;
    const std::uint32_t nw = rec[4 + slot];
    // carry the exit face on
    const std::uint32_t ik = k0 ? i0 : k1_ ? i1 : i2, ik1 = k0 ? i1 : k1_ ? i2 : i0;
    const float qxk = k0 ? ax : k1_ ? bx : cx_, qxk1 = k0 ? bx : k1_ ? cx_ : ax;
    const float qyk = k0 ? ay : k1_ ? by : cy_, qyk1 = k0 ? by : k1_ ? cy_ : ay;
    const float qzk = k0 ? az : k1_ ? bz : cz_, qzk1 = k0 ? bz : k1_ ? cz_ : az;
    L.id[0][l] = ik;
    L.id[1][l] = ik1;
    L.id[2][l] = V;
    L.qx[0][l] = qxk;
    L.qx[1][l] = qxk1;
    L.qx[2][l] = qvx;
    L.qy[0][l] = qyk;
    L.qy[1][l] = qyk1;
    L.qy[2][l] = qvy;
    L.qz[0][l] = qzk;
    L.qz[1][l] = qzk1;
    L.qz[2][l] = qvz;
    L.s[0][l] = sk;
    L.s[1][l] = sk1;
    L.s[2][l] = sv;
    L.t[0][l] = tk;
    L.t[1][l] = tk1;
    L.t[2][l] = tv;
    L.e[0][l] = e0;
    L.e[1][l] = e1;
    L.e[2][l] = e2;
    L.segCell[l] = c;
    L.segT0[l] = t0;
    L.segS0[l] = s0;
    L.t0[l] = t1;
    L.s0[l] = s1;
    L.next[l] = nw;
    L.fallback[l] = fallback;
    const bool inside = nw != kNoCell;
    L.cell[l] = inside ? nw >> 2 : c;
    L.fin[l] = inside ? nw & 3u : L.fin[l];
  }
}

}  // namespace ptvr::raycast
