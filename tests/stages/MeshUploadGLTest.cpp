// The mesh upload: what the buffers hold, that a new time step uploads only the scalars
// (into the other slot, leaving the one the last draw read), that a new mesh or array
// uploads everything, and that a mesh too large for the GPU is refused by name.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "../common/StatsChecks.h"
#include "../gl/GLTestFixture.h"
#include "StageTestScenes.h"
#include "core/Error.h"
#include "gl/BufferLimits.h"
#include "render/Counters.h"
#include "stages/MeshUpload.h"
#include "stages/StageOwner.h"

namespace ptvr {
namespace {

using MeshUploadGLTest = BackendGLTest;

const StageOwner kOwner{"TestRenderer", "test"};

template <class T>
std::vector<T> contents(GLuint buffer, std::size_t count) {
  std::vector<T> v(count);
  glGetNamedBufferSubData(buffer, 0, GLsizeiptr(count * sizeof(T)), v.data());
  return v;
}
template <class T>
std::vector<T> contents(const GLBuffer& buffer, std::size_t count) {
  return contents<T>(buffer.id(), count);
}

double upload(MeshUpload& stage, const TetMesh& mesh, std::size_t array = 0) {
  FrameStats stats;
  stage.update(mesh, array, queryBufferLimits(), stats);
  return test::counter(stats, counter::kScalarBytesUploaded);
}

TEST_P(MeshUploadGLTest, BuffersHoldTheMesh) {
  const TetMesh mesh = test::unitCube(2);
  MeshUpload stage(kOwner);
  EXPECT_TRUE(stage.stale(mesh, 0));
  EXPECT_EQ(upload(stage, mesh), double(mesh.vertexCount() * sizeof(float)));
  EXPECT_FALSE(stage.stale(mesh, 0));
  const auto positions = contents<glm::vec4>(stage.positions(), mesh.vertexCount());
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
    EXPECT_EQ(positions[v], glm::vec4(mesh.positions[v], 1.f)) << "vertex " << v;
  EXPECT_EQ(contents<Tet>(stage.cells(), mesh.cellCount()), mesh.tets);
  EXPECT_EQ(contents<float>(stage.scalars(), mesh.vertexCount()), mesh.arrays[0].values);
  EXPECT_EQ(stage.scalarSlot(), 0);
  // positions and cells 16 bytes each, two scalar slots of 4
  EXPECT_EQ(stage.bytes(), mesh.vertexCount() * (16 + 4 + 4) + mesh.cellCount() * 16);
  // the same mesh again uploads nothing
  EXPECT_EQ(upload(stage, mesh), 0.0);
}

TEST_P(MeshUploadGLTest, ANewRevisionUploadsOnlyTheScalarsIntoTheOtherSlot) {
  TetMesh mesh = test::unitCube(2);
  MeshUpload stage(kOwner);
  upload(stage, mesh);
  const GLuint positions = stage.positions().id(), cells = stage.cells().id();
  const GLuint slot0 = stage.scalars().id();
  const std::vector<float> first = mesh.arrays[0].values;

  for (float& s : mesh.arrays[0].values) s = 2.f * s + 1.f;
  ++mesh.arrays[0].revision;
  EXPECT_FALSE(stage.stale(mesh, 0));
  EXPECT_EQ(upload(stage, mesh), double(mesh.vertexCount() * sizeof(float)));
  EXPECT_EQ(stage.scalarSlot(), 1);
  EXPECT_NE(stage.scalars().id(), slot0);
  EXPECT_EQ(stage.positions().id(), positions);
  EXPECT_EQ(stage.cells().id(), cells);
  EXPECT_EQ(contents<float>(stage.scalars(), mesh.vertexCount()), mesh.arrays[0].values);
  // the slot the last draw read still holds its values
  EXPECT_EQ(contents<float>(slot0, mesh.vertexCount()), first);

  // the same revision again: nothing; the next one goes back into slot 0
  EXPECT_EQ(upload(stage, mesh), 0.0);
  ++mesh.arrays[0].revision;
  EXPECT_GT(upload(stage, mesh), 0.0);
  EXPECT_EQ(stage.scalarSlot(), 0);
  EXPECT_EQ(stage.scalars().id(), slot0);
}

TEST_P(MeshUploadGLTest, ANewMeshOrArrayUploadsEverything) {
  TetMesh mesh = test::unitCube(2);
  mesh.arrays.push_back({"y", std::vector<float>(mesh.vertexCount(), 0.5f)});
  MeshUpload stage(kOwner);
  upload(stage, mesh, 0);
  ++mesh.arrays[0].revision;
  upload(stage, mesh, 0);
  ASSERT_EQ(stage.scalarSlot(), 1);

  EXPECT_TRUE(stage.stale(mesh, 1));
  EXPECT_EQ(upload(stage, mesh, 1), double(mesh.vertexCount() * sizeof(float)));
  EXPECT_EQ(stage.scalarSlot(), 0);
  EXPECT_EQ(contents<float>(stage.scalars(), mesh.vertexCount()), mesh.arrays[1].values);

  const TetMesh other = test::unitCube(3);
  EXPECT_TRUE(stage.stale(other, 0));
  upload(stage, other);
  EXPECT_EQ(contents<Tet>(stage.cells(), other.cellCount()), other.tets);
}

TEST_P(MeshUploadGLTest, GradientsGoUpOncePerRevisionAndOnlyWhenWanted) {
  TetMesh mesh = test::unitCube(2);
  MeshUpload stage(kOwner);
  const BufferLimits limits = queryBufferLimits();
  upload(stage, mesh);
  auto gradients = [&](bool wanted) {
    FrameStats stats;
    stage.updateGradients(mesh, 0, wanted, limits, stats);
    return test::counter(stats, counter::kGradientBytesUploaded);
  };
  EXPECT_EQ(gradients(false), 0.0);
  EXPECT_FALSE(stage.gradients());
  EXPECT_EQ(gradients(true), double(mesh.vertexCount() * 16));
  const auto g = contents<glm::vec4>(stage.gradients(), mesh.vertexCount());
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
    EXPECT_EQ(g[v], glm::vec4(mesh.vertexGradients(0)[v], 0.f)) << "vertex " << v;
  EXPECT_EQ(gradients(true), 0.0);
  ++mesh.arrays[0].revision;
  EXPECT_EQ(gradients(false), 0.0);  // not wanted: stays as it is
  EXPECT_EQ(gradients(true), double(mesh.vertexCount() * 16));
}

TEST_P(MeshUploadGLTest, AMeshTooLargeIsRefusedBeforeAnyUpload) {
  TetMesh mesh = test::unitCube(2);
  mesh.sourcePath = "wing.vtu";
  MeshUpload stage(kOwner);
  BufferLimits limits = queryBufferLimits();
  limits.maxShaderStorageBlockSize = mesh.vertexCount() * 16;  // positions fit, cells do not
  FrameStats stats;
  try {
    stage.update(mesh, 0, limits, stats);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("TestRenderer: wing.vtu: the tetrahedra buffer (" +
                       std::to_string(mesh.cellCount()) + " cells x 16 bytes)"),
              std::string::npos)
        << msg;
  }
  EXPECT_TRUE(stage.stale(mesh, 0));
  EXPECT_EQ(stage.bytes(), 0u);
}

PTVR_INSTANTIATE_BACKENDS(MeshUploadGLTest);

}  // namespace
}  // namespace ptvr
