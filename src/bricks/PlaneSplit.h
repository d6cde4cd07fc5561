#pragma once
// One step of the brick partition: a mesh cut in two at an axis-aligned plane, exactly.
// Cells entirely on one side (vertices on the plane allowed) go to that side whole; cells
// across it are clipped (bricks/TetClip.h). A new vertex lies on the plane, on its cut
// edge, with every point array interpolated linearly along the edge, so the field is the
// same function on both meshes; cells around a cut edge share the new vertex, so each
// side's cells stay face-conforming.
#include <cstddef>

#include "core/TetMesh.h"

namespace ptvr::bricks {

// An axis-aligned plane in the mesh's local (origin-relative, float) coordinates.
struct AxisPlane {
  int axis = 0;      // 0, 1, 2: x, y, z
  float value = 0;   // a float, so that new vertices lie on the plane exactly
};

struct SplitResult {
  TetMesh below, above;             // positions[axis] ≤ value and ≥ value
  std::size_t cutCells = 0;         // cells of the input that were clipped
  std::size_t newVertices = 0;      // cut edges
  std::size_t snappedVertices = 0;  // vertices near the plane counted as on it
  // Shape: q = |volume| / (longest edge)³; a piece is a sliver when its q is under
  // kSliverRatio of its cell's. Snapping keeps every cut at least kSnapRatio of an edge
  // from its ends, which bounds q(piece) / q(cell) below by about kSnapRatio² (a prism
  // over a corner that small): kSliverRatio is a tenth of that.
  std::size_t slivers = 0;
  double minShapeRatio = 1;         // the smallest q(piece) / q(cell) seen
  static constexpr double kSnapRatio = 1e-3;
  static constexpr double kSliverRatio = 1e-7;
};

// Splits `mesh` at `plane`; `parallel` runs its loops with OpenMP (off when the caller
// already runs splits in parallel). Deterministic: the output does not depend on the
// thread count. The two meshes keep `mesh`'s origin, array names and source path.
SplitResult splitAtPlane(const TetMesh& mesh, const AxisPlane& plane, bool parallel);

// The vertices splitAtPlane would snap onto `plane` (its SplitResult::snappedVertices),
// without splitting.
std::size_t snappedAt(const TetMesh& mesh, const AxisPlane& plane, bool parallel);

// A plane near `plane` at which `snapped(value)` is 0, for a cut that must not snap: the
// decision to snap a vertex depends on the cells around it, so two meshes that share a
// face but not all the cells around its vertices (two ranks' fragments) could decide it
// differently and cut that face differently. Tries the value itself, then values moved by
// fractions of `step` within (lo, hi); returns the first clear one, or `plane` when none
// is (then the caller snaps). `snapped` may be a collective (the same calls on every rank).
template <class Snapped>
AxisPlane planeClearOfSnaps(AxisPlane plane, float step, float lo, float hi, Snapped&& snapped) {
  static constexpr float kMoves[] = {0.f, 0.37f, -0.29f, 0.61f, -0.53f, 0.17f, -0.83f, 0.91f};
  for (float m : kMoves) {
    AxisPlane p = plane;
    p.value = plane.value + m * step;
    if (m != 0.f && !(p.value > lo && p.value < hi)) continue;
    if (snapped(p) == 0) return p;
  }
  return plane;
}

}  // namespace ptvr::bricks
