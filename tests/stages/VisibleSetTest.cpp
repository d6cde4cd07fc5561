// The visible set: the cells culling keeps, and a version that changes when the set can
// have changed and only then (what the order stage's reuse rests on).
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "../common/StatsChecks.h"
#include "StageTestScenes.h"
#include "render/Counters.h"
#include "stages/VisibleSet.h"

namespace ptvr {
namespace {

using test::hasNote;

struct Frame {
  VisibleCells cells;
  FrameStats stats;
};

Frame update(VisibleSet& set, const TetMesh& mesh, const TransferFunction& tf,
             const glm::dmat4& clip, std::vector<float> iso = {}, bool volume = true) {
  Frame f;
  f.cells = set.update({.mesh = mesh, .array = 0, .tf = tf, .isoValues = iso, .volume = volume,
                        .localToClip = clip},
                       f.stats);
  return f;
}

TEST(VisibleSetTest, CullingOffKeepsEveryCell) {
  const TetMesh mesh = test::unitCube(4);
  VisibleSet set(false);
  const Frame f = update(set, mesh, test::slabTf(), test::localToClip(mesh, test::framing(mesh)));
  EXPECT_EQ(f.cells.count, mesh.cellCount());
  EXPECT_TRUE(f.cells.cells.empty());  // "all", as Sorter::sort takes it
  EXPECT_FALSE(f.cells.version.frustum);
  EXPECT_EQ(test::counter(f.stats, counter::kCellsCulled), 0.0);
  EXPECT_EQ(test::counter(f.stats, counter::kCellsOutsideView), 0.0);
  EXPECT_EQ(test::counter(f.stats, counter::kCellsDrawn), double(mesh.cellCount()));
  FrameStats notes;
  set.addNotes(notes);
  EXPECT_TRUE(notes.notes.empty());
}

TEST(VisibleSetTest, EmptySpaceCullingKeepsTheCellsThatCanShow) {
  const TetMesh mesh = test::unitCube(5);
  const TransferFunction tf = test::slabTf();
  VisibleSet set(true);
  const Frame f = update(set, mesh, tf, test::localToClip(mesh, test::framing(mesh)));
  const std::vector<std::uint32_t> expected =
      visibleCells(tf, cellScalarRanges(mesh, mesh.arrays[0].values));
  ASSERT_LT(expected.size(), mesh.cellCount());
  EXPECT_EQ(std::vector<std::uint32_t>(f.cells.cells.begin(), f.cells.cells.end()), expected);
  EXPECT_EQ(f.cells.count, expected.size());
  EXPECT_EQ(f.cells.emptyCulled, mesh.cellCount() - expected.size());
  EXPECT_EQ(test::counter(f.stats, counter::kCellsCulled), double(f.cells.emptyCulled));
  EXPECT_EQ(test::counter(f.stats, counter::kCellsDrawn), double(expected.size()));
  FrameStats notes;
  set.addNotes(notes);
  EXPECT_TRUE(hasNote(notes, "cells have zero opacity over their scalar range"));

  // An iso-value keeps the cells that hold it; without the volume only those.
  const Frame iso = update(set, mesh, tf, test::localToClip(mesh, test::framing(mesh)), {0.1f});
  EXPECT_GT(iso.cells.count, f.cells.count);
  const Frame surfaces =
      update(set, mesh, tf, test::localToClip(mesh, test::framing(mesh)), {0.1f}, false);
  for (const std::uint32_t c : surfaces.cells.cells) {
    const ScalarRange r = cellScalarRanges(mesh, mesh.arrays[0].values)[c];
    EXPECT_TRUE(r.lo <= 0.1f && 0.1f <= r.hi) << "cell " << c;
  }
  FrameStats volumeOff;
  set.addNotes(volumeOff);
  EXPECT_TRUE(hasNote(volumeOff, "cells hold no iso-value (volume off)"));
}

TEST(VisibleSetTest, VersionChangesOnlyWhenTheSetChanges) {
  TetMesh mesh = test::unitCube(4);
  const glm::dmat4 clip = test::localToClip(mesh, test::framing(mesh));
  VisibleSet set(true);
  const VisibleVersion v0 = update(set, mesh, test::slabTf(), clip).cells.version;
  EXPECT_EQ(update(set, mesh, test::slabTf(), clip).cells.version, v0);
  // colour, unit distance and the height of the opacity change nothing visible
  EXPECT_EQ(update(set, mesh, test::slabTf(0.3, {1, 0, 0}), clip).cells.version, v0);
  // a new time step with the same values: ranges recomputed, same cells
  ++mesh.arrays[0].revision;
  EXPECT_EQ(update(set, mesh, test::slabTf(), clip).cells.version, v0);
  // a new time step that moves the slab
  for (float& s : mesh.arrays[0].values) s = 1.f - s * 0.5f;
  ++mesh.arrays[0].revision;
  const VisibleVersion v1 = update(set, mesh, test::slabTf(), clip).cells.version;
  EXPECT_NE(v1, v0);
  // an opacity curve that shows more cells
  const VisibleVersion v2 = update(set, mesh, TransferFunction({{0.0, {1, 1, 1}, 1.0}}), clip).cells.version;
  EXPECT_NE(v2, v1);
  // an iso-value, and the volume switch, can change the set
  const VisibleVersion v3 = update(set, mesh, test::slabTf(), clip, {0.95f}).cells.version;
  EXPECT_NE(v3, v2);
  EXPECT_NE(update(set, mesh, test::slabTf(), clip, {0.95f}, false).cells.version, v3);
}

TEST(VisibleSetTest, ANewMeshOrArrayIsANewSetEvenWithCullingOff) {
  const TetMesh a = test::unitCube(3);
  const TetMesh b = a;  // a copy is another mesh (TetMesh::id), with the same cell ids
  const glm::dmat4 clip = test::localToClip(a, test::framing(a));
  VisibleSet set(false);
  const VisibleVersion va = update(set, a, test::slabTf(), clip).cells.version;
  EXPECT_EQ(update(set, a, test::slabTf(), clip).cells.version, va);
  EXPECT_NE(update(set, b, test::slabTf(), clip).cells.version, va);
}

TEST(VisibleSetTest, FrustumCullingLeavesOutBlocksOffScreen) {
  const TetMesh mesh = test::unitCube(12);  // 10,368 cells: 41 blocks
  TransferFunction opaque({{0.0, {1, 1, 1}, 1.0}});
  VisibleSet set(true);
  const Frame whole = update(set, mesh, opaque, test::localToClip(mesh, test::framing(mesh)));
  EXPECT_EQ(whole.cells.count, mesh.cellCount());
  EXPECT_FALSE(whole.cells.version.frustum);

  Camera close = test::framing(mesh);
  close.zoom(4);
  const glm::dmat4 clip = test::localToClip(mesh, close);
  const Frame zoomed = update(set, mesh, opaque, clip);
  EXPECT_GT(zoomed.cells.outsideView, 0u);
  EXPECT_EQ(zoomed.cells.count + zoomed.cells.outsideView, mesh.cellCount());
  ASSERT_TRUE(zoomed.cells.version.frustum);
  EXPECT_EQ(*zoomed.cells.version.frustum, clip);
  EXPECT_EQ(zoomed.cells.version.cells, whole.cells.version.cells);
  EXPECT_TRUE(std::is_sorted(zoomed.cells.cells.begin(), zoomed.cells.cells.end()));
  EXPECT_EQ(test::counter(zoomed.stats, counter::kCellsOutsideView), double(zoomed.cells.outsideView));
  FrameStats notes;
  set.addNotes(notes);
  EXPECT_TRUE(hasNote(notes, std::to_string(zoomed.cells.outsideView) +
                                 " cells lie in blocks outside the view frustum"));

  // Frustum culling applies to what empty-space culling kept.
  const Frame both = update(set, mesh, test::slabTf(), clip);
  EXPECT_EQ(both.cells.count + both.cells.outsideView + both.cells.emptyCulled, mesh.cellCount());
  EXPECT_LT(both.cells.count, zoomed.cells.count);
}

TEST(VisibleSetTest, NothingVisibleIsAnEmptySet) {
  const TetMesh mesh = test::unitCube(3);
  VisibleSet set(true);
  const Frame f = update(set, mesh, TransferFunction({{0.0, {1, 1, 1}, 0.0}}),
                         test::localToClip(mesh, test::framing(mesh)));
  EXPECT_EQ(f.cells.count, 0u);
  EXPECT_EQ(f.cells.emptyCulled, mesh.cellCount());
  EXPECT_EQ(f.cells.outsideView, 0u);
}

}  // namespace
}  // namespace ptvr
