// The bitonic sorter (GL compute) on every headless backend and both pass variants:
// permutations, agreement with `std` on the same keys, any N, ties, subsets.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "core/Error.h"
#include "gl/Bindings.h"
#include "gl/GL.h"
#include "gl/Handles.h"
#include "sort/gl/BitonicSorter.h"
#include "sort/gl/GlSorters.h"
#include "sort/DepthKeys.h"
#include "sort/testing/SyntheticMeshes.h"
#include "tests/gl/GLTestFixture.h"
#include "SortTestUtil.h"

namespace ptvr {
namespace {

const bool kGlSorters = (registerGlSorters(), true);  // "bitonic" from the registry

using testing::isPermutationOf;
using testing::kuhnGrid;
using testing::randomView;

constexpr BitonicVariant kVariants[] = {BitonicVariant::global, BitonicVariant::fused,
                                        BitonicVariant::local};

std::unique_ptr<BitonicSorter> makeBitonic(const TetMesh& mesh, BitonicVariant variant) {
  auto s = std::make_unique<BitonicSorter>(DepthKeyKind::centroid, BitonicOptions{variant});
  s->prepare(mesh);
  return s;
}

std::vector<std::uint32_t> stdOrder(const TetMesh& mesh, const SortView& v,
                                    std::span<const std::uint32_t> cells = {}) {
  auto s = createSorter("std");
  s->prepare(mesh);
  return s->sort(v, cells).order;
}

// A Kuhn grid with integer corners has centroids on a 1/4 grid, and its local origin (the
// bounds centre) on a 1/2 grid. With an integer eye or an axis direction every key is then
// exact in float on the GPU and in double on the CPU: the orders must be equal, ties
// included (they are many with such eyes), which checks the tie-break as well.
std::vector<SortView> exactViews() {
  return {{{-3, 2, 17}, glm::normalize(glm::dvec3(3, -2, -17)), false},
          {{1, 2, 3}, {0, 0, -1}, false},  // inside the grid: keys tie in rings
          {{0, 0, 0}, {0, 0, 1}, true},
          {{0, 0, 0}, {-1, 0, 0}, true},
          {{0, 0, 0}, {0, 1, 0}, true}};
}

using BitonicSorterGLTest = BackendGLTest;

// 630 cells; the second copy sits 1e6 from the world origin, where only keys computed
// relative to the mesh (the local frame) keep float precision.
TEST_P(BitonicSorterGLTest, PermutationNonIncreasingInCpuKeys) {
  for (const glm::dvec3 corner : {glm::dvec3(10.1, -3.3, 2.9), glm::dvec3(1e6, -2e6, 3e6)}) {
    const TetMesh mesh = kuhnGrid(3, 5, 7, 0.37, corner);
    const auto centroids = cellCentroids(mesh);
    for (const auto variant : kVariants) {
      auto s = makeBitonic(mesh, variant);
      std::mt19937 rng(11);
      for (int i = 0; i < 6; ++i) {
        const SortView v = randomView(mesh, rng, i % 2 == 1);
        const SortResult r = s->sort(v);
        ASSERT_TRUE(isPermutationOf(r.order, {}, mesh.cellCount())) << "view " << i;
        EXPECT_FALSE(r.exact);
        // The GPU computes the keys in float from float offsets, the CPU in double before
        // rounding: a few float ulps of the largest key apart at most.
        const LocalView lv = localView(mesh, v);
        float maxKey = 0;
        for (const auto& c : centroids) maxKey = std::max(maxKey, std::abs(depthKey(c, lv)));
        const float tolerance = 8 * 1.2e-7f * maxKey;
        for (std::size_t k = 1; k < r.order.size(); ++k)
          ASSERT_GE(depthKey(centroids[r.order[k - 1]], lv) + tolerance,
                    depthKey(centroids[r.order[k]], lv))
              << toString(variant) << " view " << i << " position " << k;
      }
    }
  }
}

TEST_P(BitonicSorterGLTest, EqualsStdWhenKeysAreExact) {
  const TetMesh mesh = kuhnGrid(3, 5, 7);
  for (const auto variant : kVariants) {
    auto s = makeBitonic(mesh, variant);
    int v = 0;
    for (const SortView& view : exactViews())
      EXPECT_EQ(s->sort(view).order, stdOrder(mesh, view)) << toString(variant) << " view " << v++;
  }
}

// N = 1, 2, 3, 630 and 100003: padded with sentinels, which must never appear.
TEST_P(BitonicSorterGLTest, AnyCellCount) {
  const TetMesh grid = kuhnGrid(26, 26, 25);  // 101400 cells
  for (const std::size_t n : {1u, 2u, 3u, 630u, 100003u}) {
    TetMesh mesh = grid;
    mesh.tets.resize(n);
    mesh.invalidate();
    for (const auto variant : kVariants) {
      auto s = makeBitonic(mesh, variant);
      for (const SortView& view : {exactViews()[0], exactViews()[3]})
        ASSERT_EQ(s->sort(view).order, stdOrder(mesh, view)) << toString(variant) << " n " << n;
    }
  }
}

TEST_P(BitonicSorterGLTest, EmptyMesh) {
  TetMesh mesh;
  auto s = makeBitonic(mesh, BitonicVariant::global);
  EXPECT_TRUE(s->sort(SortView{}).order.empty());
}

// All keys equal (copies of one tet): the tie-break by input position keeps input order.
TEST_P(BitonicSorterGLTest, EqualKeysKeepInputOrder) {
  TetMesh mesh;
  std::vector<glm::dvec3> world;
  const std::uint32_t copies = 1000;
  for (std::uint32_t i = 0; i < copies; ++i) {
    for (glm::dvec3 p : {glm::dvec3(0, 0, 0), {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}) world.push_back(p);
    mesh.tets.push_back({4 * i, 4 * i + 1, 4 * i + 2, 4 * i + 3});
  }
  mesh.setWorldPositions(world);
  std::vector<std::uint32_t> ids(copies);
  std::iota(ids.begin(), ids.end(), 0u);
  const std::vector<std::uint32_t> reversed(ids.rbegin(), ids.rend());
  for (const auto variant : kVariants) {
    auto s = makeBitonic(mesh, variant);
    const SortView v{{3, 4, 5}, glm::normalize(glm::dvec3(-3, -4, -5)), false};
    EXPECT_EQ(s->sort(v).order, ids) << toString(variant);
    EXPECT_EQ(s->sort(v, reversed).order, reversed) << toString(variant);
  }
}

TEST_P(BitonicSorterGLTest, SubsetsInAnyOrder) {
  const TetMesh mesh = kuhnGrid(6, 5, 4);
  std::mt19937 rng(12);
  std::vector<std::uint32_t> subset;
  for (std::uint32_t c = 0; c < mesh.cellCount(); ++c)
    if (rng() % 3 != 0) subset.push_back(c);
  std::shuffle(subset.begin(), subset.end(), rng);
  std::vector<std::uint32_t> small(subset.begin(), subset.begin() + 37);
  for (const auto variant : kVariants) {
    auto s = makeBitonic(mesh, variant);
    for (const auto* cells : {&subset, &small})
      for (const SortView& view : exactViews()) {
        const SortResult r = s->sort(view, *cells);
        ASSERT_TRUE(isPermutationOf(r.order, *cells, mesh.cellCount()));
        EXPECT_EQ(r.order, stdOrder(mesh, view, *cells)) << toString(variant);
      }
    // Back to the whole mesh after a subset: nothing of the subset is left over.
    EXPECT_EQ(s->sort(exactViews()[0]).order, stdOrder(mesh, exactViews()[0]));
  }
}

TEST_P(BitonicSorterGLTest, BadSubsetNamesTheCell) {
  const TetMesh mesh = kuhnGrid(1, 1, 1);
  auto s = makeBitonic(mesh, BitonicVariant::global);
  const std::vector<std::uint32_t> bad{0, 1, 9};
  try {
    (void)s->sort(SortView{}, bad);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cell 9, but the mesh has 6 cells"), std::string::npos)
        << e.what();
  }
}

// The order left on the GPU is the one read back; without readback only the GPU has it.
TEST_P(BitonicSorterGLTest, OrderBufferHoldsTheOrder) {
  const TetMesh mesh = kuhnGrid(4, 3, 5);
  const SortView view = exactViews()[0];
  auto s = makeBitonic(mesh, BitonicVariant::global);
  EXPECT_FALSE(s->onGpu()) << "the order is read back as well";
  EXPECT_TRUE(s->needsGL());
  const SortResult r = s->sort(view);
  ASSERT_NE(s->glOrderBuffer(), 0u);
  std::vector<std::uint32_t> gpu(r.order.size());
  glGetNamedBufferSubData(s->glOrderBuffer(), 0, GLsizeiptr(gpu.size() * 4), gpu.data());
  EXPECT_EQ(gpu, r.order);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes[0].find("readback"), std::string::npos) << r.notes[0];

  BitonicSorter noReadback(DepthKeyKind::centroid, {BitonicVariant::local, false});
  EXPECT_TRUE(noReadback.onGpu());
  noReadback.prepare(mesh);
  EXPECT_TRUE(noReadback.sort(view).order.empty());
  std::fill(gpu.begin(), gpu.end(), 0u);
  glGetNamedBufferSubData(noReadback.glOrderBuffer(), 0, GLsizeiptr(gpu.size() * 4), gpu.data());
  EXPECT_EQ(gpu, r.order);
}

// The renderer's own buffers on the shared binding points survive a sort().
TEST_P(BitonicSorterGLTest, RestoresProgramAndBindings) {
  const TetMesh mesh = kuhnGrid(2, 2, 2);
  auto s = makeBitonic(mesh, BitonicVariant::fused);
  GLBuffer mine = GLBuffer::create();
  glNamedBufferData(mine.id(), 16, nullptr, GL_STATIC_DRAW);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboPositions, mine.id());
  glUseProgram(0);
  (void)s->sort(exactViews()[0]);
  GLint bound = -1, program = -1;
  glGetIntegeri_v(GL_SHADER_STORAGE_BUFFER_BINDING, binding::ssboPositions, &bound);
  glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  EXPECT_EQ(GLuint(bound), mine.id());
  EXPECT_EQ(program, 0);
}

TEST_P(BitonicSorterGLTest, FromTheRegistry) {
  const TetMesh mesh = kuhnGrid(2, 3, 4);
  auto s = createSorter("bitonic");
  EXPECT_EQ(s->name(), "bitonic");
  s->prepare(mesh);
  const SortView view = exactViews()[2];
  EXPECT_EQ(s->sort(view).order, stdOrder(mesh, view));
}

PTVR_INSTANTIATE_BACKENDS(BitonicSorterGLTest);

// No context needed below.
TEST(BitonicSorter, UnknownNamesListValidOnes) {
  try {
    (void)createSorter("bitonik");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--sorter: unknown sorter 'bitonik'; valid: bitonic, mpvonc, radix, std");
  }
  try {
    (void)parseBitonicVariant("shared");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "PTVR_BITONIC_VARIANT: unknown bitonic variant 'shared'; valid: global, fused, local");
  }
  SorterOptions power;
  power.key = "power";
  try {
    (void)createSorter("bitonic", power);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "BitonicSorter: depth key 'power' is not supported on the GPU; supported: centroid");
  }
}

TEST(BitonicSorter, SortBeforePrepareIsAnError) {
  BitonicSorter s;
  EXPECT_THROW((void)s.sort(SortView{}), Error);
}

}  // namespace
}  // namespace ptvr
