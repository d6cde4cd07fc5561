#pragma once
// `mpvonc`: Williams' Meshed Polyhedra Visibility Ordering (MPVO) with a heuristic for
// non-convex meshes (MPVONC), "Visibility Ordering Meshed Polyhedra", ACM TOG 11(2), 1992.
//
// Precomputed once per mesh (prepare): the plane of every interior face, in double, in
// the mesh's local coordinates, oriented from one of its cells to the other (FacePlane.h).
// Per view: each interior face becomes an arc from the cell behind it to the cell in front
// of it (by the side of the plane the eye lies on; parallel views: the sign against the
// direction of projection), and the cells are ordered topologically with Kahn's algorithm
// (an explicit FIFO in the output array: no recursion, any mesh size). Sources (cells
// with nothing behind them across an interior face) are released one at a time in
// descending depth key (DepthKeys.h; centroid unless asked): the next source enters only
// when the queue has run dry. That release order is this sorter's non-convex heuristic (MPVONC in spirit:
// Williams also starts non-convex meshes from boundary cells taken in depth order; the
// details here are ours, not a transcription of the paper). On convex meshes any
// release order gives the same guarantee.
//
// Guarantee: every interior face is drawn in the right order unless a cycle had to be
// broken (then only the faces into the released cells, at most 4 per cycle broken).
// That is a correct back-to-front order (SortResult::exact) when the mesh boundary is
// convex (TetMesh::boundaryConvex) and no cycle was broken; Delaunay meshes have no
// cycles in any view.
// When it can be wrong:
//  - Non-convex meshes (and a cell subset, whose culled cells count as absent, turning
//    their faces into boundary): where a ray leaves the mesh and re-enters it (a
//    concavity, a hole, separate components, a culled region) the cells on either side of
//    the gap share no face, so nothing orders them; their order comes only from the
//    depth-key release of sources and can be wrong. exact is false whenever the
//    boundary is not convex or a proper subset is sorted. (ordersThroughNeighbors() is
//    true, so the HAPT renderer sorts every cell, the culled ones too, and drops those
//    from the order afterwards: culling then changes neither the order nor the image.)
//  - Cycles (non-Delaunay meshes, folded (overlapping) geometry, round-off on nearly flat
//    faces): when the queue empties with cells left, the remaining cell with the largest
//    depth key (ties: lowest id) is released although something behind it is not
//    yet drawn. Deterministic; counted in SortResult::cyclesBroken.
//  - Faces whose plane contains the eye and degenerate faces give no arc (either order is
//    right for them).
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "sort/DepthKeys.h"
#include "sort/FacePlane.h"
#include "sort/Sorter.h"

namespace ptvr {

class MpvoncSorter final : public Sorter {
public:
  // `key` orders the release of sources and the choice of the cell that breaks a cycle.
  explicit MpvoncSorter(DepthKeyKind key = DepthKeyKind::centroid) : kind_(key) {}
  std::string name() const override { return "mpvonc"; }
  bool ordersThroughNeighbors() const override { return true; }
  void prepare(const TetMesh& mesh) override;
  SortResult sort(const SortView& view, std::span<const std::uint32_t> cells = {}) override;

  std::size_t interiorFaceCount() const { return planes_.size(); }

private:
  static constexpr std::uint32_t kNoFace = 0xFFFFFFFFu;

  DepthKeyKind kind_;
  const TetMesh* mesh_ = nullptr;
  const std::vector<std::array<std::int32_t, 4>>* neighbors_ = nullptr;
  bool convex_ = false;
  std::vector<FacePlane> planes_;                 // one per interior face, n from "a" to "b"
  std::vector<std::array<std::uint32_t, 4>> faceRef_;  // per cell slot: face << 1 | (cell is b)
  CellDepthKeys keys_;
  // Per-view scratch, kept between calls.
  std::vector<std::int8_t> side_;      // per face: +1 a behind b, -1 b behind a, 0 none
  std::vector<std::uint8_t> inDegree_;  // per cell: unsatisfied cells behind it
  std::vector<std::uint8_t> outMask_;   // per cell: bit f set = the neighbour across f is in front
  std::vector<std::uint8_t> present_;   // per cell, subset sorts only
};

}  // namespace ptvr
