#pragma once
// Exact clipping of one tetrahedron at a plane, split conformingly into tetrahedra.
//
// The tetrahedron's vertices are classified by their signed distances d to the plane
// (d < 0 below, d > 0 above, d == 0 on it). A tetrahedron with vertices strictly on both
// sides is cut; the point where an edge with one vertex strictly below and one strictly
// above crosses the plane is a new vertex, named by the edge (the caller gives it one id,
// so every cell around the edge shares it). The pieces on each side are a tetrahedron, a
// pyramid (with a quad base) or a prism (three quads). A quad face is split along the
// diagonal through its vertex of smallest id, as are the prism's quads; this is the rule
// of Dompierre, Labbé, Vallet & Camarero ("How to Subdivide Pyramids, Prisms and
// Hexahedra into Tetrahedra", IMR 1999): two cells sharing a quad see the same four ids
// and so pick the same diagonal, and the prism's three choices never form the one
// cyclic pattern that has no tetrahedralisation.
//
// Pure index math: orientation is left to the caller (it has the positions).
#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>

namespace ptvr::bricks {

using VertexId = std::uint32_t;
using ClipTet = std::array<VertexId, 4>;

// An edge that crosses the plane, by its two vertex ids, smaller first.
struct CutEdge {
  VertexId a, b;
  friend bool operator==(const CutEdge&, const CutEdge&) = default;
  friend auto operator<=>(const CutEdge&, const CutEdge&) = default;
};

inline CutEdge cutEdge(VertexId u, VertexId v) { return u < v ? CutEdge{u, v} : CutEdge{v, u}; }

// The pieces of one cut tetrahedron: up to three tetrahedra below and three above.
struct ClipPieces {
  std::array<ClipTet, 3> below{}, above{};
  int belowCount = 0, aboveCount = 0;
};

// -1, 0 or +1: which side of the plane a signed distance puts a vertex on.
inline int planeSide(double d) { return d < 0 ? -1 : (d > 0 ? 1 : 0); }

// True when the tetrahedron has vertices strictly on both sides.
inline bool crossesPlane(const std::array<double, 4>& d) {
  bool below = false, above = false;
  for (double x : d) {
    below |= x < 0;
    above |= x > 0;
  }
  return below && above;
}

// Calls edge(CutEdge) for each edge of `t` that crosses the plane (0 to 4 of them).
template <class F>
void forEachCutEdge(const std::array<VertexId, 4>& t, const std::array<double, 4>& d, F&& edge) {
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (planeSide(d[i]) * planeSide(d[j]) < 0) edge(cutEdge(t[i], t[j]));
}

namespace detail {

// The quad (p, q, r, s), in cyclic order, split along its diagonal through the vertex of
// smallest id: true for the diagonal p–r, false for q–s.
inline bool diagonalPR(VertexId p, VertexId q, VertexId r, VertexId s) {
  return std::min(p, r) < std::min(q, s);
}

// The pyramid with quad base (p, q, r, s) in cyclic order and apex `apex`: two tetrahedra.
inline void splitPyramid(VertexId apex, VertexId p, VertexId q, VertexId r, VertexId s,
                         std::array<ClipTet, 3>& out, int& count) {
  if (diagonalPR(p, q, r, s)) {
    out[count++] = {apex, p, q, r};
    out[count++] = {apex, p, r, s};
  } else {
    out[count++] = {apex, q, r, s};
    out[count++] = {apex, q, s, p};
  }
}

// The prism with triangles (a0, a1, a2) and (b0, b1, b2), edges ai–bi: three tetrahedra.
// The vertex of smallest id is the apex of the corner tetrahedron cut off the other
// triangle; what is left is a pyramid over the quad opposite it.
inline void splitPrism(std::array<VertexId, 3> a, std::array<VertexId, 3> b,
                       std::array<ClipTet, 3>& out, int& count) {
  int at = 0;
  VertexId smallest = a[0];
  for (int k = 0; k < 3; ++k) {
    if (a[k] < smallest) smallest = a[k], at = k;
    if (b[k] < smallest) smallest = b[k], at = k + 3;
  }
  if (at >= 3) {
    std::swap(a, b);
    at -= 3;
  }
  std::rotate(a.begin(), a.begin() + at, a.end());
  std::rotate(b.begin(), b.begin() + at, b.end());
  // a[0] is the smallest: the quads (a0 a1 b1 b0) and (a2 a0 b0 b2) take diagonals from it.
  out[count++] = {a[0], b[0], b[1], b[2]};
  splitPyramid(a[0], a[1], a[2], b[2], b[1], out, count);
}

}  // namespace detail

// The pieces of tetrahedron `t` (ids) with signed distances `d`, which must cross the
// plane (crossesPlane(d)); cut(CutEdge) gives the id of the new vertex on a cut edge.
template <class CutId>
ClipPieces clipTet(const std::array<VertexId, 4>& t, const std::array<double, 4>& d, CutId&& cut) {
  std::array<int, 4> lo{}, hi{}, on{};  // slots of the vertices below, above and on it
  int nl = 0, nh = 0, no = 0;
  for (int i = 0; i < 4; ++i) {
    const int s = planeSide(d[i]);
    if (s < 0) lo[nl++] = i;
    else if (s > 0) hi[nh++] = i;
    else on[no++] = i;
  }
  ClipPieces pieces;
  // Solves the case with fewer (or as many) vertices below than above; `flip` swaps the
  // sides for the mirrored cases.
  const bool flip = nl > nh;
  if (flip) std::swap(lo, hi), std::swap(nl, nh);
  auto& one = flip ? pieces.above : pieces.below;   // the side of the lone vertex (or pair)
  auto& many = flip ? pieces.below : pieces.above;
  int& oneCount = flip ? pieces.aboveCount : pieces.belowCount;
  int& manyCount = flip ? pieces.belowCount : pieces.aboveCount;
  auto m = [&](int i, int j) { return cut(cutEdge(t[i], t[j])); };
  const int a = lo[0];
  if (nl == 1 && nh == 1) {  // two vertices on the plane: a tetrahedron each side
    const VertexId x = m(a, hi[0]);
    one[oneCount++] = {t[a], x, t[on[0]], t[on[1]]};
    many[manyCount++] = {x, t[hi[0]], t[on[0]], t[on[1]]};
  } else if (nl == 1 && nh == 2) {  // one on the plane: a tetrahedron and a pyramid
    const int b = hi[0], c = hi[1];
    const VertexId mb = m(a, b), mc = m(a, c), z = t[on[0]];
    one[oneCount++] = {t[a], mb, mc, z};
    detail::splitPyramid(z, t[b], t[c], mc, mb, many, manyCount);
  } else if (nl == 1 && nh == 3) {  // a tetrahedron and a prism
    const int b = hi[0], c = hi[1], e = hi[2];
    const VertexId mb = m(a, b), mc = m(a, c), me = m(a, e);
    one[oneCount++] = {t[a], mb, mc, me};
    detail::splitPrism({t[b], t[c], t[e]}, {mb, mc, me}, many, manyCount);
  } else {  // two and two: a prism each side
    const int b = lo[1], c = hi[0], e = hi[1];
    const VertexId mac = m(a, c), mae = m(a, e), mbc = m(b, c), mbe = m(b, e);
    detail::splitPrism({t[a], mac, mae}, {t[b], mbc, mbe}, one, oneCount);
    detail::splitPrism({t[c], mac, mbc}, {t[e], mae, mbe}, many, manyCount);
  }
  return pieces;
}

}  // namespace ptvr::bricks
