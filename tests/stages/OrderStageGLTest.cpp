// The order stage: the buffer holds the sorter's back-to-front order of the visible cells;
// the order is reused while the view and the visible set's version stay, the sorter is
// prepared once per mesh, and MPVONC's order is filtered after sorting every cell.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

#include "../common/StatsChecks.h"
#include "../gl/GLTestFixture.h"
#include "StageTestScenes.h"
#include "core/Error.h"
#include "render/Counters.h"
#include "sort/Sorter.h"
#include "sort/gl/GlSorters.h"
#include "stages/OrderStage.h"

namespace ptvr {
namespace {

const bool kGlSorters = (registerGlSorters(), true);  // "bitonic", as the front ends have it

using OrderStageGLTest = BackendGLTest;
using test::hasNote;

const StageOwner kOwner{"TestRenderer", "test"};

std::vector<std::uint32_t> contents(GLuint buffer, std::size_t count) {
  std::vector<std::uint32_t> v(count);
  glGetNamedBufferSubData(buffer, 0, GLsizeiptr(count * sizeof(std::uint32_t)), v.data());
  return v;
}

// Every third cell, as culling might leave them.
std::vector<std::uint32_t> everyThird(const TetMesh& mesh) {
  std::vector<std::uint32_t> cells;
  for (std::uint32_t c = 0; c < mesh.cellCount(); c += 3) cells.push_back(c);
  return cells;
}

VisibleCells visibleOf(const TetMesh& mesh, const std::vector<std::uint32_t>& cells,
                       std::uint64_t version) {
  VisibleCells v;
  v.cells = cells;
  v.count = cells.size();
  v.emptyCulled = mesh.cellCount() - cells.size();
  v.version.cells = version;
  return v;
}

VisibleCells allOf(const TetMesh& mesh, std::uint64_t version) {
  VisibleCells v;
  v.count = mesh.cellCount();
  v.version.cells = version;
  return v;
}

struct Sorted {
  GLuint buffer = 0;
  FrameStats stats;
};

Sorted sort(OrderStage& stage, const TetMesh& mesh, const SortView& view, const VisibleCells& visible) {
  Sorted s;
  s.buffer = stage.update(mesh, view, visible, s.stats);
  return s;
}

TEST_P(OrderStageGLTest, TheBufferHoldsTheSortersOrderOfTheVisibleCells) {
  const TetMesh mesh = test::unitCube(3);
  const SortView view = sortViewFrom(test::framing(mesh));
  const std::vector<std::uint32_t> cells = everyThird(mesh);
  OrderStage stage(kOwner, "std");
  const Sorted s = sort(stage, mesh, view, visibleOf(mesh, cells, 1));
  auto reference = createSorter("std");
  reference->prepare(mesh);
  EXPECT_EQ(contents(s.buffer, cells.size()), reference->sort(view, cells).order);
  EXPECT_EQ(test::counter(s.stats, counter::kCellsSorted), double(cells.size()));
  EXPECT_EQ(test::counter(s.stats, counter::kOrderBytesUploaded), double(cells.size() * 4));
  EXPECT_EQ(test::counter(s.stats, counter::kSortSkipped), 0.0);
  EXPECT_EQ(stage.bytes(), mesh.cellCount() * 4);  // sized for every cell, once per mesh
}

TEST_P(OrderStageGLTest, TheOrderIsReusedWhileViewAndVisibleVersionStay) {
  const TetMesh mesh = test::unitCube(3);
  const Camera camera = test::framing(mesh);
  const SortView view = sortViewFrom(camera);
  OrderStage stage(kOwner, "radix");
  const Sorted first = sort(stage, mesh, view, allOf(mesh, 1));
  const Sorted again = sort(stage, mesh, view, allOf(mesh, 1));
  EXPECT_EQ(again.buffer, first.buffer);
  EXPECT_EQ(test::counter(again.stats, counter::kSortSkipped), 1.0);
  EXPECT_EQ(test::counter(again.stats, counter::kOrderBytesUploaded), 0.0);
  EXPECT_TRUE(hasNote(again.stats, "sort skipped: view and visible cells unchanged"));
  EXPECT_EQ(contents(again.buffer, mesh.cellCount()), contents(first.buffer, mesh.cellCount()));

  Camera turned = camera;
  turned.azimuth(40);
  EXPECT_EQ(test::counter(sort(stage, mesh, sortViewFrom(turned), allOf(mesh, 1)).stats,
                    counter::kSortSkipped),
            0.0);
  EXPECT_EQ(test::counter(sort(stage, mesh, sortViewFrom(turned), allOf(mesh, 2)).stats,
                    counter::kSortSkipped),
            0.0);
  VisibleCells framed = allOf(mesh, 2);  // same cells version, frustum culling now on
  framed.version.frustum = glm::dmat4(2.0);
  EXPECT_EQ(test::counter(sort(stage, mesh, sortViewFrom(turned), framed).stats, counter::kSortSkipped), 0.0);
  EXPECT_EQ(test::counter(sort(stage, mesh, sortViewFrom(turned), framed).stats, counter::kSortSkipped), 1.0);
}

TEST_P(OrderStageGLTest, TheSorterIsPreparedOncePerMesh) {
  const TetMesh a = test::unitCube(2), b = test::unitCube(3);
  const SortView view = sortViewFrom(test::framing(a));
  OrderStage stage(kOwner, "std");
  EXPECT_EQ(test::counter(sort(stage, a, view, allOf(a, 1)).stats, counter::kSorterPrepares), 1.0);
  EXPECT_EQ(test::counter(sort(stage, a, view, allOf(a, 1)).stats, counter::kSorterPrepares), 0.0);
  // a new mesh is prepared and sorted even where the visible version happens to match
  const Sorted onB = sort(stage, b, view, allOf(b, 1));
  EXPECT_EQ(test::counter(onB.stats, counter::kSorterPrepares), 1.0);
  EXPECT_EQ(test::counter(onB.stats, counter::kSortSkipped), 0.0);
  EXPECT_EQ(stage.bytes(), b.cellCount() * 4);
}

TEST_P(OrderStageGLTest, MpvoncIsFilteredAfterSortingEveryCell) {
  const TetMesh mesh = test::unitCube(3);
  const SortView view = sortViewFrom(test::framing(mesh));
  const std::vector<std::uint32_t> cells = everyThird(mesh);
  OrderStage stage(kOwner, "mpvonc");
  const Sorted s = sort(stage, mesh, view, visibleOf(mesh, cells, 1));
  auto reference = createSorter("mpvonc");
  reference->prepare(mesh);
  std::vector<std::uint32_t> expected = reference->sort(view).order;
  std::erase_if(expected, [](std::uint32_t c) { return c % 3 != 0; });
  EXPECT_EQ(contents(s.buffer, cells.size()), expected);
  EXPECT_EQ(test::counter(s.stats, counter::kCellsSorted), double(mesh.cellCount()));
  EXPECT_TRUE(hasNote(s.stats, "sort: mpvonc ordered all " + std::to_string(mesh.cellCount()) +
                                   " cells and the culled ones were dropped from the order"));
}

TEST_P(OrderStageGLTest, NothingVisibleSortsNothing) {
  const TetMesh mesh = test::unitCube(2);
  OrderStage stage(kOwner, "radix");
  const Sorted s = sort(stage, mesh, sortViewFrom(test::framing(mesh)), visibleOf(mesh, {}, 1));
  EXPECT_EQ(test::counter(s.stats, counter::kSortSkipped), 1.0);
  EXPECT_TRUE(hasNote(s.stats, "sort skipped: every cell is culled"));
  for (const auto& [name, value] : s.stats.counters) EXPECT_NE(name, counter::kCellsSorted);
}

TEST_P(OrderStageGLTest, BitonicDrawsFromItsOwnBuffer) {
  const TetMesh mesh = test::unitCube(3);
  const std::vector<std::uint32_t> cells = everyThird(mesh);
  OrderStage stage(kOwner, "bitonic");
  const Sorted s = sort(stage, mesh, sortViewFrom(test::framing(mesh)), visibleOf(mesh, cells, 1));
  ASSERT_TRUE(stage.sorter().onGpu());
  EXPECT_EQ(s.buffer, stage.sorter().glOrderBuffer());
  EXPECT_EQ(test::counter(s.stats, counter::kOrderBytesUploaded), 0.0);
  EXPECT_TRUE(hasNote(s.stats, "sorter: bitonic: order stays on the GPU"));
  EXPECT_EQ(stage.bytes(), 0u);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<std::uint32_t> order = contents(s.buffer, cells.size());
  std::sort(order.begin(), order.end());
  EXPECT_EQ(order, cells);  // a permutation of the visible cells
}

TEST(OrderStageTest, AnUnknownSorterListsTheValidOnes) {
  try {
    OrderStage stage(kOwner, "quick");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("unknown sorter 'quick'; valid: bitonic, mpvonc, radix, std"), std::string::npos)
        << msg;
  }
}

PTVR_INSTANTIATE_BACKENDS(OrderStageGLTest);

}  // namespace
}  // namespace ptvr
