#pragma once
// The packet step in xsimd, for one instruction set (A): included by PacketStepSse2.cpp
// and PacketStepAvx2.cpp, each compiled for its own. Every operation is the one of
// RayWalk::walk in the same order (and no contraction), so each lane's numbers are the
// scalar walk's bit for bit.
#include <xsimd/xsimd.hpp>

#include "raycast/PacketLanes.h"

namespace ptvr::raycast {

template <class A>
void stepLanesXsimd(Lanes& L, const WalkMesh::Cell* cells, const glm::vec4* vertices) {
  using F = xsimd::batch<float, A>;
  using I = xsimd::batch<std::int32_t, A>;
  using BF = xsimd::batch_bool<float, A>;
  constexpr std::size_t B = F::size;
  const auto* cw = reinterpret_cast<const std::int32_t*>(cells);
  const auto* vf = reinterpret_cast<const float*>(vertices);
  const F zero(0.f), one(1.f);
  for (std::size_t l = 0; l < std::size_t(kLanes); l += B) {
    auto ld = [l](const float* p) { return F::load_aligned(p + l); };
    auto ldi = [l](const std::uint32_t* p) {
      return I::load_aligned(reinterpret_cast<const std::int32_t*>(p) + l);
    };
    auto sti = [l](std::uint32_t* p, const I& v) {
      v.store_aligned(reinterpret_cast<std::int32_t*>(p) + l);
    };
    const I c = ldi(L.cell), fin = ldi(L.fin);
    const I base = c << 3;
    const I c0 = I::gather(cw, base), c1 = I::gather(cw, base + 1), c2 = I::gather(cw, base + 2);
    const I V = I::gather(cw, base + fin);
    const I vb = V << 2;
    const F qvx = F::gather(vf, vb) - ld(L.ox), qvy = F::gather(vf, vb + 1) - ld(L.oy),
            qvz = F::gather(vf, vb + 2) - ld(L.oz), sv = F::gather(vf, vb + 3);
    const F dx = ld(L.dx), dy = ld(L.dy), dz = ld(L.dz);
    const F tv = dx * qvx + dy * qvy + dz * qvz;
    const F ax = ld(L.qx[0]), ay = ld(L.qy[0]), az = ld(L.qz[0]);
    const F bx = ld(L.qx[1]), by = ld(L.qy[1]), bz = ld(L.qz[1]);
    const F cx = ld(L.qx[2]), cy = ld(L.qy[2]), cz = ld(L.qz[2]);
    // edgeValue(d, qv, q[k]): V → id[k]
    const F v0 = dx * (qvy * az - qvz * ay) + dy * (qvz * ax - qvx * az) + dz * (qvx * ay - qvy * ax);
    const F v1 = dx * (qvy * bz - qvz * by) + dy * (qvz * bx - qvx * bz) + dz * (qvx * by - qvy * bx);
    const F v2 = dx * (qvy * cz - qvz * cy) + dy * (qvz * cx - qvx * cz) + dz * (qvx * cy - qvy * cx);
    const I i0 = ldi(L.id[0]), i1 = ldi(L.id[1]), i2 = ldi(L.id[2]);
    // !positive(v, V, id): negative with the tie-break
    const BF p0 = !((v0 > zero) | ((v0 == zero) & xsimd::bool_cast(V < i0)));
    const BF p1 = !((v1 > zero) | ((v1 == zero) & xsimd::bool_cast(V < i1)));
    const BF p2 = !((v2 > zero) | ((v2 == zero) & xsimd::bool_cast(V < i2)));
    const BF x0 = p0 & !p1, x1 = p1 & !p2, x2 = p2 & !p0;
    const BF none = !(x0 | x1 | x2);
    const F ea = ld(L.e[0]), eb = ld(L.e[1]), ec = ld(L.e[2]);
    auto minf = [](const F& a, const F& b) { return xsimd::select(b < a, b, a); };  // std::min
    const F m0 = minf(minf(-ea, v1), -v0), m1 = minf(minf(-eb, v2), -v1), m2 = minf(minf(-ec, v0), -v2);
    // the scalar fallback's choice: the first of the largest
    const BF kf0 = !((m1 > m0) | (m2 > m0));
    const BF kf1 = (m1 > m0) & !(m2 > m1);
    const BF k0 = x0 | (none & kf0), k1 = x1 | (none & kf1);
    const auto ik0 = xsimd::bool_cast(k0), ik1m = xsimd::bool_cast(k1);
    auto sel = [&](const F& a, const F& b, const F& cc) {
      return xsimd::select(k0, a, xsimd::select(k1, b, cc));
    };
    auto seli = [&](const I& a, const I& b, const I& cc) {
      return xsimd::select(ik0, a, xsimd::select(ik1m, b, cc));
    };
    const F vk = sel(v0, v1, v2), vk1 = sel(v1, v2, v0);
    const F e0 = sel(ea, eb, ec), e1 = -vk1, e2 = vk;
    auto max0 = [&](const F& x) { return xsimd::select(zero < x, x, zero); };  // std::max(0, x)
    F w0 = max0(-e1), w1 = max0(-e2), w2 = max0(-e0);
    const F w = w0 + w1 + w2;
    const BF hasWeight = w > zero;
    const F inv = one / xsimd::select(hasWeight, w, one);
    w0 = w0 * inv;
    w1 = w1 * inv;
    w2 = w2 * inv;
    const F ta = ld(L.t[0]), tb = ld(L.t[1]), tc = ld(L.t[2]);
    const F sa = ld(L.s[0]), sb = ld(L.s[1]), sc = ld(L.s[2]);
    const F tk = sel(ta, tb, tc), tk1 = sel(tb, tc, ta);
    const F sk = sel(sa, sb, sc), sk1 = sel(sb, sc, sa);
    const F t0 = ld(L.t0), s0 = ld(L.s0);
    F t1 = xsimd::select(hasWeight, w0 * tk + w1 * tk1 + w2 * tv, t0);
    const F s1 = xsimd::select(hasWeight, w0 * sk + w1 * sk1 + w2 * sv, s0);
    t1 = xsimd::select(t1 < t0, t0, t1);  // std::max(t1, t0)
    const I opposite = seli(i2, i0, i1);
    const I slot = xsimd::select(c0 == opposite, I(0),
                                 xsimd::select(c1 == opposite, I(1), xsimd::select(c2 == opposite, I(2), I(3))));
    const I nw = I::gather(cw, base + 4 + slot);
    const BF fell = none;
    // carry the exit face (id[k], id[k1], V) on
    sti(L.id[0], seli(i0, i1, i2));
    sti(L.id[1], seli(i1, i2, i0));
    sti(L.id[2], V);
    sel(ax, bx, cx).store_aligned(L.qx[0] + l);
    sel(bx, cx, ax).store_aligned(L.qx[1] + l);
    qvx.store_aligned(L.qx[2] + l);
    sel(ay, by, cy).store_aligned(L.qy[0] + l);
    sel(by, cy, ay).store_aligned(L.qy[1] + l);
    qvy.store_aligned(L.qy[2] + l);
    sel(az, bz, cz).store_aligned(L.qz[0] + l);
    sel(bz, cz, az).store_aligned(L.qz[1] + l);
    qvz.store_aligned(L.qz[2] + l);
    sk.store_aligned(L.s[0] + l);
    sk1.store_aligned(L.s[1] + l);
    sv.store_aligned(L.s[2] + l);
    tk.store_aligned(L.t[0] + l);
    tk1.store_aligned(L.t[1] + l);
    tv.store_aligned(L.t[2] + l);
    e0.store_aligned(L.e[0] + l);
    e1.store_aligned(L.e[1] + l);
    e2.store_aligned(L.e[2] + l);
    sti(L.segCell, c);
    t0.store_aligned(L.segT0 + l);
    s0.store_aligned(L.segS0 + l);
    t1.store_aligned(L.t0 + l);
    s1.store_aligned(L.s0 + l);
    sti(L.next, nw);
    sti(L.fallback, xsimd::select(xsimd::bool_cast(fell), I(1), I(0)));
    const auto inside = nw != I(-1);
    sti(L.cell, xsimd::select(inside, nw >> 2, c));
    sti(L.fin, xsimd::select(inside, nw & I(3), fin));
  }
}

}  // namespace ptvr::raycast
