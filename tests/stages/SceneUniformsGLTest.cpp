// The scene's uniform blocks: the transfer function and the iso-surfaces in the std140
// layout hapt_transfer.glsl and hapt_iso.glsl read, recreated only when a count changes,
// and refused by name when a block exceeds GL_MAX_UNIFORM_BLOCK_SIZE.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "../common/StatsChecks.h"
#include "../gl/GLTestFixture.h"
#include "core/Error.h"
#include "render/Counters.h"
#include "stages/SceneUniforms.h"

namespace ptvr {
namespace {

using SceneUniformsGLTest = BackendGLTest;

const StageOwner kOwner{"TestRenderer", "test"};

std::vector<glm::vec4> contents(const GLBuffer& buffer, std::size_t count) {
  std::vector<glm::vec4> v(count);
  glGetNamedBufferSubData(buffer.id(), 0, GLsizeiptr(count * sizeof(glm::vec4)), v.data());
  return v;
}

TEST(SceneUniformsTest, IsoSurfacesAreSortedStably) {
  const std::vector<IsoSurface> sorted =
      sortedIsoSurfaces({{0.7, {1, 0, 0}, 1}, {0.2, {0, 1, 0}, 1}, {0.7, {0, 0, 1}, 1}});
  ASSERT_EQ(sorted.size(), 3u);
  EXPECT_EQ(sorted[0].value, 0.2);
  EXPECT_EQ(sorted[1].color, glm::dvec3(1, 0, 0));  // ties keep the scene's order
  EXPECT_EQ(sorted[2].color, glm::dvec3(0, 0, 1));
  EXPECT_EQ(isoValues(sorted), (std::vector<float>{0.2f, 0.7f, 0.7f}));
}

TEST_P(SceneUniformsGLTest, TheTransferFunctionBlockHoldsXTauAndColour) {
  SceneUniforms stage(kOwner);
  const BufferLimits limits = queryBufferLimits();
  const TransferFunction tf({{0.0, {1, 0, 0}, 0.5}, {2.0, {0, 1, 0}, 1.0}}, 4.0);
  EXPECT_EQ(stage.uploadTransferFunction(tf, limits), 2);
  EXPECT_EQ(contents(stage.transferFunction(), 4),
            (std::vector<glm::vec4>{{0, 0.125f, 0, 0}, {2, 0.25f, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}}));
  const GLuint id = stage.transferFunction().id();
  stage.uploadTransferFunction(TransferFunction({{0.0, {1, 1, 1}, 1}, {1.0, {1, 1, 1}, 0}}), limits);
  EXPECT_EQ(stage.transferFunction().id(), id);  // same count: refilled
  // no nodes: one transparent node
  EXPECT_EQ(stage.uploadTransferFunction(TransferFunction(), limits), 1);
  EXPECT_EQ(contents(stage.transferFunction(), 2), (std::vector<glm::vec4>(2, glm::vec4(0.f))));
}

TEST_P(SceneUniformsGLTest, TheIsoBlockHoldsValuesAndColours) {
  SceneUniforms stage(kOwner);
  const BufferLimits limits = queryBufferLimits();
  FrameStats none;
  stage.uploadIsoSurfaces({}, limits, none);
  EXPECT_EQ(test::counter(none, counter::kIsoSurfaces), 0.0);
  const std::vector<IsoSurface> iso = {{0.25, {1, 0.5, 0}, 0.75}, {0.5, {0, 0, 1}, 1}};
  FrameStats two;
  stage.uploadIsoSurfaces(iso, limits, two);
  EXPECT_EQ(test::counter(two, counter::kIsoSurfaces), 2.0);
  EXPECT_EQ(contents(stage.isoSurfaces(), 4),
            (std::vector<glm::vec4>{{0.25f, 0, 0, 0}, {0.5f, 0, 0, 0}, {1, 0.5f, 0, 0.75f}, {0, 0, 1, 1}}));
  EXPECT_EQ(stage.bytes(), 64u);  // the iso block alone: no transfer function went up
}

TEST_P(SceneUniformsGLTest, BlocksOverTheLimitAreRefusedByName) {
  SceneUniforms stage(kOwner);
  BufferLimits limits = queryBufferLimits();
  limits.maxUniformBlockSize = 64;  // two nodes, two iso-surfaces
  const TransferFunction three({{0.0, {1, 1, 1}, 1}, {0.5, {1, 1, 1}, 1}, {1.0, {1, 1, 1}, 1}});
  try {
    stage.uploadTransferFunction(three, limits);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "TestRenderer::render: the transfer function has 3 nodes; this GL allows 2");
  }
  FrameStats stats;
  try {
    stage.uploadIsoSurfaces(std::vector<IsoSurface>(3), limits, stats);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "TestRenderer::render: --iso: 3 iso-surfaces; this GL allows 2");
  }
}

PTVR_INSTANTIATE_BACKENDS(SceneUniformsGLTest);

}  // namespace
}  // namespace ptvr
