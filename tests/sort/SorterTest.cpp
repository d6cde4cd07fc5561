// One suite, run against every registered sorter (sorterNames()). It is built twice:
// ptvr_sort_test runs the CPU sorters; ptvr_sort_suite_gl_test (PTVR_SORTER_SUITE_GL)
// runs the sorters that need a GL context, with one headless context current for the
// whole process.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "core/Error.h"
#include "sort/Sorter.h"
#include "sort/gl/GlSorters.h"
#include "sort/testing/SyntheticMeshes.h"
#include "SortTestUtil.h"
#ifdef PTVR_SORTER_SUITE_GL
#include "gl/Context.h"
#endif

namespace ptvr {
namespace {

// Every sorter the front ends offer, the GL ones included (creating one needs no context);
// each build of the suite then runs the ones it can.
const bool kGlSorters = (registerGlSorters(), true);

using testing::isPermutationOf;
using testing::kuhnGrid;
using testing::randomView;

// Parameter: "name" or "name:key" (every sorter runs with each depth key).
class AnySorter : public ::testing::TestWithParam<std::string> {
protected:
  std::string sorterName() const { return GetParam().substr(0, GetParam().find(':')); }
  std::unique_ptr<Sorter> make(const TetMesh& mesh) {
    SorterOptions options;
    if (const auto colon = GetParam().find(':'); colon != std::string::npos)
      options.key = GetParam().substr(colon + 1);
    auto s = createSorter(sorterName(), options);
    EXPECT_EQ(s->name(), sorterName());
    s->prepare(mesh);
    return s;
  }
};

#ifdef PTVR_SORTER_SUITE_GL
// The GL sorters: one headless context, current while the suite runs.
class HeadlessContext : public ::testing::Environment {
public:
  void SetUp() override { context_ = createHeadlessContext("egl", true); }
  void TearDown() override { context_.reset(); }

private:
  std::unique_ptr<Context> context_;
};
const auto* const kContext = ::testing::AddGlobalTestEnvironment(new HeadlessContext);
constexpr bool kGLSorters = true;
#else
constexpr bool kGLSorters = false;
#endif

// Every sorter with each depth key it offers (the GPU sorter computes centroid keys only).
std::vector<std::string> sortersWithKeys() {
  std::vector<std::string> all;
  for (const auto& n : sorterNames()) {
    if (createSorter(n)->needsGL() != kGLSorters) continue;
    all.push_back(n);
    if (!kGLSorters) all.push_back(n + ":power");
  }
  return all;
}

TEST_P(AnySorter, EmptyMesh) {
  TetMesh mesh;
  auto s = make(mesh);
  const SortResult r = s->sort(SortView{});
  EXPECT_TRUE(r.order.empty());
  EXPECT_EQ(countVisibilityViolations(mesh, SortView{}, r.order), 0u);
}

TEST_P(AnySorter, OneCell) {
  TetMesh mesh = kuhnGrid(1, 1, 1);
  mesh.tets.resize(1);
  mesh.invalidate();
  auto s = make(mesh);
  EXPECT_EQ(s->sort(SortView{{5, 5, 5}, {-1, 0, 0}, false}).order, std::vector<std::uint32_t>{0});
}

// 3×5×7 cubes: 630 cells, not a power of two; perspective and orthographic views.
TEST_P(AnySorter, PermutationOfAllCells) {
  const TetMesh mesh = kuhnGrid(3, 5, 7);
  auto s = make(mesh);
  std::mt19937 rng(1);
  for (int i = 0; i < 20; ++i) {
    const SortResult r = s->sort(randomView(mesh, rng, i % 2 == 1));
    ASSERT_TRUE(isPermutationOf(r.order, {}, mesh.cellCount())) << "view " << i;
    EXPECT_GE(r.seconds, 0.0);
  }
}

TEST_P(AnySorter, PermutationOfSubsetInAnyOrder) {
  const TetMesh mesh = kuhnGrid(4, 4, 4);
  auto s = make(mesh);
  std::mt19937 rng(2);
  std::vector<std::uint32_t> subset;
  for (std::uint32_t c = 0; c < mesh.cellCount(); ++c)
    if (rng() % 3 != 0) subset.push_back(c);
  std::vector<std::uint32_t> reversed(subset.rbegin(), subset.rend());
  std::shuffle(subset.begin(), subset.end(), rng);
  for (const auto* cells : {&subset, &reversed}) {
    const SortResult r = s->sort(randomView(mesh, rng, false), *cells);
    EXPECT_TRUE(isPermutationOf(r.order, *cells, mesh.cellCount()));
    EXPECT_FALSE(r.exact) << "a proper subset is never guaranteed";
  }
}

// What ordersThroughNeighbors() promises: a sorter that returns false orders a subset
// (in increasing ids, as the renderer's culling passes it) exactly as the full order
// restricted to it, so culling cannot reorder the cells that stay. MPVONC returns true.
TEST_P(AnySorter, SubsetOrderIsTheFullOrderRestricted) {
  const TetMesh mesh = kuhnGrid(5, 5, 5);
  auto s = make(mesh);
  EXPECT_EQ(s->ordersThroughNeighbors(), sorterName() == "mpvonc");
  if (s->ordersThroughNeighbors()) GTEST_SKIP() << sorterName() << " orders through neighbours";
  std::mt19937 rng(7);
  std::vector<std::uint8_t> keep(mesh.cellCount());
  std::vector<std::uint32_t> subset;
  for (std::uint32_t c = 0; c < mesh.cellCount(); ++c)
    if ((keep[c] = rng() % 4 == 0)) subset.push_back(c);
  for (bool parallel : {false, true}) {
    const SortView v = randomView(mesh, rng, parallel);
    std::vector<std::uint32_t> restricted = s->sort(v).order;
    std::erase_if(restricted, [&](std::uint32_t c) { return !keep[c]; });
    EXPECT_EQ(s->sort(v, subset).order, restricted) << (parallel ? "parallel" : "perspective");
  }
}

// Same view twice, same order: no state leaks between calls.
TEST_P(AnySorter, Deterministic) {
  const TetMesh mesh = kuhnGrid(5, 4, 3);
  auto s = make(mesh);
  std::mt19937 rng(3);
  const SortView v = randomView(mesh, rng, false);
  const auto first = s->sort(v).order;
  (void)s->sort(randomView(mesh, rng, true));
  EXPECT_EQ(s->sort(v).order, first);
}

// Disjoint copies of one tetrahedron at one place: every depth key is equal and no face is
// shared. Ties must keep the input order (the key sorters are stable; MPVONC releases
// equal-depth sources by id).
TEST_P(AnySorter, EqualKeysKeepInputOrder) {
  TetMesh mesh;
  std::vector<glm::dvec3> world;
  const std::size_t copies = 1000;
  for (std::size_t i = 0; i < copies; ++i) {
    const auto base = static_cast<std::uint32_t>(world.size());
    for (glm::dvec3 p : {glm::dvec3(0, 0, 0), {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}) world.push_back(p);
    mesh.tets.push_back({base, base + 1, base + 2, base + 3});
  }
  mesh.setWorldPositions(world);
  auto s = make(mesh);
  const SortView v{{3, 4, 5}, glm::normalize(glm::dvec3(-3, -4, -5)), false};
  std::vector<std::uint32_t> ids(copies);
  std::iota(ids.begin(), ids.end(), 0u);
  EXPECT_EQ(s->sort(v).order, ids);
  if (sorterName() != "mpvonc") {  // MPVONC orders equal-depth sources by id, not by input
    std::vector<std::uint32_t> reversed(ids.rbegin(), ids.rend());
    EXPECT_EQ(s->sort(v, reversed).order, reversed);
  }
}

TEST_P(AnySorter, BadSubsetNamesTheCell) {
  const TetMesh mesh = kuhnGrid(1, 1, 1);
  auto s = make(mesh);
  const std::vector<std::uint32_t> bad{0, 1, 9};
  try {
    (void)s->sort(SortView{}, bad);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cell 9, but the mesh has 6 cells"), std::string::npos)
        << e.what();
  }
  const std::vector<std::uint32_t> twice{0, 2, 2};
  EXPECT_THROW((void)s->sort(SortView{}, twice), Error);
}

TEST_P(AnySorter, KeySortersAreNeverExact) {
  const TetMesh mesh = kuhnGrid(3, 3, 3);
  auto s = make(mesh);
  std::mt19937 rng(4);
  const SortResult r = s->sort(randomView(mesh, rng, false));
  EXPECT_EQ(r.exact, sorterName() == "mpvonc");
}

// A face cycle: no order is right, every sorter still returns every cell.
TEST_P(AnySorter, CycleStillGivesAPermutation) {
  const TetMesh mesh = testing::threeCellCycle();
  auto s = make(mesh);
  const SortView v{testing::cycleEye(), glm::normalize(-testing::cycleEye()), false};
  const SortResult r = s->sort(v);
  ASSERT_TRUE(isPermutationOf(r.order, {}, 3));
  EXPECT_GE(countVisibilityViolations(mesh, v, r.order), 1u) << "a cycle cannot be satisfied";
  EXPECT_FALSE(r.exact);
}

// SPX: real, strongly non-convex, inconsistently oriented, with a degenerate cell.
TEST_P(AnySorter, NonConvexSpx) {
  const TetMesh mesh = testing::readUcdTets(PTVR_SHARED_MESHES "/spx/spx.inp");
  if (mesh.cellCount() == 0) GTEST_SKIP() << "spx.inp not found under " PTVR_SHARED_MESHES;
  ASSERT_EQ(mesh.cellCount(), 12936u);
  ASSERT_FALSE(mesh.boundaryConvex());
  auto s = make(mesh);
  std::mt19937 rng(5);
  for (int i = 0; i < 6; ++i) {
    const SortView v = randomView(mesh, rng, i % 2 == 1, 2.0);
    const SortResult r = s->sort(v);
    ASSERT_TRUE(isPermutationOf(r.order, {}, mesh.cellCount()));
    EXPECT_FALSE(r.exact);
    const std::size_t violations = countVisibilityViolations(mesh, v, r.order);
    if (sorterName() == "mpvonc") {  // only faces into cells released from a cycle can fail
      EXPECT_LE(violations, 4 * r.cyclesBroken);
    }
    RecordProperty("violations_view" + std::to_string(i), std::to_string(violations));
  }
}

INSTANTIATE_TEST_SUITE_P(Registered, AnySorter, ::testing::ValuesIn(sortersWithKeys()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           std::string name = p.param;
                           std::replace(name.begin(), name.end(), ':', '_');
                           return name;
                         });

#ifndef PTVR_SORTER_SUITE_GL
TEST(SorterRegistry, UnknownNameListsValidOnes) {
  try {
    (void)createSorter("x");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--sorter: unknown sorter 'x'; valid: bitonic, mpvonc, radix, std");
  }
}

TEST(SorterRegistry, UnknownKeyListsValidOnes) {
  SorterOptions options;
  options.key = "median";
  try {
    (void)createSorter("radix", options);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--sort-key: unknown depth key 'median'; valid: centroid, power");
  }
}

TEST(SorterRegistry, NamesAreCreatable) {
  ASSERT_FALSE(sorterNames().empty());
  for (const auto& n : sorterNames()) EXPECT_EQ(createSorter(n)->name(), n);
}
#endif

}  // namespace
}  // namespace ptvr
