// Frustum culling of cell blocks: never drops a cell that reaches into the view volume,
// drops most of what lies outside a zoomed-in view, nothing in a whole-mesh view.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "core/Camera.h"
#include "culling/FrustumCulling.h"
#include "sort/testing/SyntheticMeshes.h"

using namespace ptvr;

namespace {

glm::dmat4 localToClip(const TetMesh& mesh, const Camera& camera, double aspect) {
  return camera.projectionMatrix(aspect) * camera.viewMatrix() *
         glm::translate(glm::dmat4(1.0), mesh.origin);
}

// True when some vertex of cell c lies inside the clip volume.
bool cellReachesIn(const TetMesh& mesh, std::size_t c, const glm::dmat4& m) {
  for (std::uint32_t v : mesh.tets[c]) {
    const glm::dvec4 p = m * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0);
    if (std::abs(p.x) <= p.w && std::abs(p.y) <= p.w && std::abs(p.z) <= p.w) return true;
  }
  return false;
}

}  // namespace

TEST(FrustumCulling, BlocksCoverEveryCellOnce) {
  const TetMesh mesh = ptvr::testing::kuhnGrid(9, 7, 5, 0.5, {1e6, 0, 0});
  const CellBlocks blocks = buildCellBlocks(mesh, 64);
  ASSERT_EQ(blocks.blockOf.size(), mesh.cellCount());
  EXPECT_EQ(blocks.blockCount(), (mesh.cellCount() + 63) / 64);
  std::vector<std::size_t> perBlock(blocks.blockCount(), 0);
  for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
    ++perBlock[blocks.blockOf[c]];
    for (std::uint32_t v : mesh.tets[c]) {
      const glm::dvec3 p(mesh.positions[v]);
      const Bounds& b = blocks.boxes[blocks.blockOf[c]];
      EXPECT_TRUE(p.x >= b.lo.x && p.y >= b.lo.y && p.z >= b.lo.z && p.x <= b.hi.x &&
                  p.y <= b.hi.y && p.z <= b.hi.z)
          << "cell " << c << " vertex " << v << " outside its block's box";
    }
  }
  for (std::size_t b = 0; b + 1 < perBlock.size(); ++b) EXPECT_EQ(perBlock[b], 64u) << "block " << b;
}

TEST(FrustumCulling, WholeMeshViewKeepsEverything) {
  const TetMesh mesh = ptvr::testing::kuhnGrid(8, 8, 8);
  const CellBlocks blocks = buildCellBlocks(mesh);
  for (bool parallel : {false, true}) {
    Camera cam = Camera::reset(mesh.bounds(), 1.0);
    cam.parallel = parallel;
    cam.azimuth(30);
    cam.elevation(20);
    cam.orthogonalizeViewUp();
    cam.resetClippingRange(mesh.bounds());
    const auto sel = selectBlocks(blocks, clipPlanes(localToClip(mesh, cam, 1.0)));
    EXPECT_EQ(sel.blocksOutside, 0u) << (parallel ? "parallel" : "perspective");
    EXPECT_EQ(cellsInFrustum(blocks, sel, {}, mesh.cellCount()).size(), mesh.cellCount());
  }
}

TEST(FrustumCulling, ZoomedViewDropsOnlyCellsOutside) {
  const TetMesh mesh = ptvr::testing::kuhnGrid(16, 16, 16, 1.0, {-5e6, 3e6, 0});
  const CellBlocks blocks = buildCellBlocks(mesh, 32);
  for (bool parallel : {false, true}) {
    Camera cam = Camera::reset(mesh.bounds(), 1.5);
    cam.parallel = parallel;
    cam.azimuth(40);
    cam.elevation(-25);
    cam.orthogonalizeViewUp();
    cam.zoom(4.0);
    // move the focal point toward one corner so that part of the view is empty too
    const glm::dvec3 shift = 0.3 * (mesh.bounds().hi - mesh.bounds().center());
    cam.position += shift;
    cam.focalPoint += shift;
    cam.resetClippingRange(mesh.bounds());
    const glm::dmat4 m = localToClip(mesh, cam, 1.5);
    const auto sel = selectBlocks(blocks, clipPlanes(m));
    const auto kept = cellsInFrustum(blocks, sel, {}, mesh.cellCount());
    std::vector<std::uint8_t> isKept(mesh.cellCount(), 0);
    for (auto c : kept) isKept[c] = 1;
    std::size_t reaching = 0;
    for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
      const bool in = cellReachesIn(mesh, c, m);
      reaching += in ? 1 : 0;
      if (in) {
        EXPECT_TRUE(isKept[c]) << "cell " << c << " reaches into the view but was culled";
      }
    }
    // Conservative, but it must earn its keep: most of what is off screen goes.
    const std::size_t outside = mesh.cellCount() - reaching;
    const std::size_t dropped = mesh.cellCount() - kept.size();
    EXPECT_GT(outside, mesh.cellCount() / 2) << "the test view should leave most cells out";
    EXPECT_GT(double(dropped), 0.6 * double(outside))
        << (parallel ? "parallel" : "perspective") << ": dropped " << dropped << " of " << outside;
  }
}

TEST(FrustumCulling, CandidatesKeepTheirOrderAndCellsBehindTheEyeGo) {
  const TetMesh mesh = ptvr::testing::kuhnGrid(10, 10, 10);
  const CellBlocks blocks = buildCellBlocks(mesh, 16);
  // camera inside the mesh looking along +x: everything behind it is outside the near plane
  Camera cam;
  cam.position = {5.0, 5.0, 5.0};
  cam.focalPoint = {6.0, 5.0, 5.0};
  cam.viewUp = {0, 0, 1};
  cam.nearClip = 0.01;
  cam.farClip = 100;
  const glm::dmat4 m = localToClip(mesh, cam, 1.0);
  const auto sel = selectBlocks(blocks, clipPlanes(m));
  std::vector<std::uint32_t> candidates;
  for (std::size_t c = mesh.cellCount(); c-- > 0;) candidates.push_back(std::uint32_t(c));  // decreasing ids
  const auto kept = cellsInFrustum(blocks, sel, candidates, mesh.cellCount());
  EXPECT_LT(kept.size(), mesh.cellCount() * 3 / 4);
  for (std::size_t i = 1; i < kept.size(); ++i) EXPECT_GT(kept[i - 1], kept[i]);
  for (std::size_t c = 0; c < mesh.cellCount(); ++c)
    if (cellReachesIn(mesh, c, m)) {
      EXPECT_NE(std::find(kept.begin(), kept.end(), std::uint32_t(c)), kept.end()) << "cell " << c;
    }
}
