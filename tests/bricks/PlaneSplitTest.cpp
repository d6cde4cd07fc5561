// bricks/PlaneSplit.h on whole meshes: a turned grid cut by an axis plane keeps its volume,
// its boundary (the only new boundary faces lie on the plane), face conformity on each
// side, a linear field exactly at the new vertices, and does not depend on the threads.
#include <gtest/gtest.h>

#include <cmath>

#include "bricks/PlaneSplit.h"
#include "BrickChecks.h"

namespace ptvr::bricks {
namespace {

constexpr double kInf = 1e300;

TEST(PlaneSplit, ATurnedGridKeepsVolumeBoundaryConformityAndALinearField) {
  const TetMesh m = test::turnedGrid(6, /*linear=*/true);
  for (int axis = 0; axis < 3; ++axis) {
    const AxisPlane plane{axis, 0.37f};  // through the middle, off every vertex
    const SplitResult r = splitAtPlane(m, plane, true);
    EXPECT_GT(r.cutCells, 20u) << "axis " << axis;
    EXPECT_EQ(r.slivers, 0u);
    const double v = test::totalVolume(m);
    EXPECT_NEAR(test::totalVolume(r.below) + test::totalVolume(r.above), v, 1e-5 * v);
    for (const TetMesh* side : {&r.below, &r.above}) {
      const double sign = side == &r.below ? -1 : 1;
      // Snapped vertices reach past the plane by at most kSnapRatio of an edge (≤ √3 here).
      const float reach = float(SplitResult::kSnapRatio * std::sqrt(3.0));
      for (const glm::vec3& p : side->positions) EXPECT_GE(sign * (p[axis] - plane.value), -reach);
      EXPECT_EQ(side->quality().nonManifoldFaces, 0u);
      // Pieces keep the cells' orientation (the grid's cells all have one sign).
      EXPECT_EQ(side->quality().negative == 0, m.quality().negative == 0);
      EXPECT_EQ(side->quality().positive == 0, m.quality().positive == 0);
      EXPECT_EQ(side->quality().degenerate, 0u);
      // A linear field is exact under linear interpolation along the cut edges.
      for (std::size_t k = 0; k < side->vertexCount(); ++k) {
        const glm::dvec3 w = side->worldPosition(std::uint32_t(k));
        EXPECT_NEAR(side->arrays[0].values[k], 2 * w.x - w.y + 3 * w.z, 2e-5);
      }
    }
    // Boundary off the plane: exactly the mesh's own boundary, no new faces inside a side.
    glm::dvec3 lo(-kInf), hi(kInf);
    lo[axis] = hi[axis] = m.origin[axis] + double(plane.value);
    const double boundary = test::boundaryAreaOffBox(m, glm::dvec3(-kInf), glm::dvec3(kInf), 0);
    const double reach = SplitResult::kSnapRatio * std::sqrt(3.0);
    const double split = test::boundaryAreaOffBox(r.below, lo, hi, reach) +
                         test::boundaryAreaOffBox(r.above, lo, hi, reach);
    EXPECT_NEAR(split, boundary, 1e-5 * boundary) << "axis " << axis;
  }
}

TEST(PlaneSplit, TheResultDoesNotDependOnTheThreads) {
  const TetMesh m = test::turnedGrid(7);
  const AxisPlane plane{1, -0.8f};
  const SplitResult a = splitAtPlane(m, plane, false), b = splitAtPlane(m, plane, true);
  EXPECT_EQ(a.below.tets, b.below.tets);
  EXPECT_EQ(a.above.tets, b.above.tets);
  EXPECT_EQ(a.below.positions, b.below.positions);
  EXPECT_EQ(a.above.arrays[0].values, b.above.arrays[0].values);
}

TEST(PlaneSplit, APlaneThroughVerticesCutsNothing) {
  const TetMesh m = testing::benchGrid(4);  // vertices at whole coordinates
  const SplitResult r = splitAtPlane(m, {2, 2.0f - float(m.origin.z)}, true);
  EXPECT_EQ(r.cutCells, 0u);
  EXPECT_EQ(r.below.cellCount() + r.above.cellCount(), m.cellCount());
  EXPECT_EQ(r.below.cellCount(), r.above.cellCount());
}

// Two tets sharing the face (a, b, v), each a fragment of its own (as two ranks hold
// them). v lies 1e-4 below the plane z = 0; the far vertex of the first is 1 above (its
// edge from v crosses 1e-4 of its length from v: snapped), the second's 0.01 above (1e-2:
// not). The two would cut their shared face differently.
TetMesh tetAt(const glm::vec3& far) {
  TetMesh m;
  m.positions = {{0, 0, -1e-4f}, {1, 0, -0.5f}, {0, 1, -0.5f}, far};
  m.tets = {{0, 1, 2, 3}};
  m.arrays.push_back({"s", {0, 1, 2, 3}, 0});
  return m;
}

TEST(PlaneSplit, SnappingDependsOnTheCellsAroundAVertexAndPlaneClearOfSnapsAvoidsIt) {
  const TetMesh first = tetAt({0.2f, 0.2f, 1.0f}), second = tetAt({0.2f, 0.2f, 0.01f});
  const AxisPlane plane{2, 0.f};
  EXPECT_EQ(snappedAt(first, plane, false), 1u);
  EXPECT_EQ(snappedAt(second, plane, false), 0u);
  EXPECT_EQ(snappedAt(first, plane, false), splitAtPlane(first, plane, false).snappedVertices);
  // Over both fragments (as the ranks' sum), a plane moved by a fraction of the step snaps
  // neither, and stays inside the box.
  int calls = 0;
  const auto both = [&](const AxisPlane& p) {
    ++calls;
    return snappedAt(first, p, false) + snappedAt(second, p, false);
  };
  const AxisPlane clear = planeClearOfSnaps(plane, 1e-2f, -0.5f, 0.01f, both);
  EXPECT_NE(clear.value, plane.value);
  EXPECT_GT(clear.value, -0.5f);
  EXPECT_LT(clear.value, 0.01f);
  EXPECT_EQ(both(clear), 0u);
  EXPECT_EQ(splitAtPlane(first, clear, false).snappedVertices, 0u);
  EXPECT_EQ(splitAtPlane(second, clear, false).snappedVertices, 0u);
  // A plane that snaps nothing is kept as it is, after one look.
  calls = 0;
  EXPECT_EQ(planeClearOfSnaps(AxisPlane{2, -0.25f}, 1e-2f, -0.5f, 0.01f, both).value, -0.25f);
  EXPECT_EQ(calls, 1);
  // When every try snaps, the plane comes back unchanged (the caller snaps).
  EXPECT_EQ(planeClearOfSnaps(plane, 1e-2f, -0.5f, 0.01f, [](const AxisPlane&) { return 1; }).value, 0.f);
}

}  // namespace
}  // namespace ptvr::bricks
