// The integration tables on the GPU: the Ψ table made once and equal to ppi::PsiTable;
// the pre-integration table equal to ppi::PreintegrationTable over the array's range and
// the longest edge, rebuilt exactly when the transfer function, the mesh or the values
// change.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include <glm/geometric.hpp>

#include "../common/StatsChecks.h"
#include "../gl/GLTestFixture.h"
#include "StageTestScenes.h"
#include "integration/PartialPreintegration.h"
#include "render/Counters.h"
#include "stages/IntegrationTables.h"

namespace ptvr {
namespace {

using IntegrationTablesGLTest = BackendGLTest;
using test::hasNote;

const StageOwner kOwner{"TestRenderer", "test"};

bool rebuilt(const FrameStats& stats) {
  for (const auto& [name, seconds] : stats.phases)
    if (name == "preint table") return true;
  return false;
}

TEST_P(IntegrationTablesGLTest, ThePsiTableIsMadeOnceAndHoldsPsi) {
  IntegrationTables tables(kOwner);
  EXPECT_EQ(tables.bytes(), 0u);
  const GLuint id = tables.psi().id();
  EXPECT_EQ(tables.psi().id(), id);
  EXPECT_EQ(tables.bytes(), 512u * 512u * 4u);
  const ppi::PsiTable psi(512);
  std::vector<float> texels(std::size_t(512) * 512);
  glGetTextureImage(id, 0, GL_RED, GL_FLOAT, GLsizei(texels.size() * sizeof(float)), texels.data());
  EXPECT_EQ(texels, psi.values());
}

TEST_P(IntegrationTablesGLTest, ThePreintegrationTableIsRebuiltOnlyWhenItsInputsChange) {
  TetMesh mesh = test::unitCube(2);
  IntegrationTables tables(kOwner);
  auto table = [&](const TransferFunction& tf, FrameStats& stats) {
    return tables.preintegration(mesh, 0, tf, ppi::ScalarAxis::Adapted, stats);
  };
  const TransferFunction tf = test::slabTf();
  FrameStats first, again, recoloured, newValues;
  const auto a = table(tf, first);
  EXPECT_TRUE(rebuilt(first));
  EXPECT_TRUE(hasNote(first, "preint table: 128x128x64 RGBA32F rebuilt in"));
  const GLuint texture = a.texture.id();

  // what the table was built from: the array's range and the longest edge
  double longest = 0;
  for (const Tet& t : mesh.tets)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        longest = std::max(longest, double(glm::distance(mesh.positions[t[i]], mesh.positions[t[j]])));
  const ScalarRange range = mesh.range(0);
  const ppi::PreintegrationTable expected(tf, range.lo, range.hi, longest);
  EXPECT_EQ(a.table.shaderAxes(), expected.shaderAxes());
  std::vector<glm::vec4> texels(expected.texels().size());
  glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, GLsizei(texels.size() * sizeof(glm::vec4)),
                    texels.data());
  EXPECT_EQ(texels, expected.texels());
  EXPECT_EQ(tables.bytes(), expected.bytes());

  table(tf, again);
  EXPECT_FALSE(rebuilt(again));
  EXPECT_TRUE(again.notes.empty());
  table(test::slabTf(1.0, {1, 0, 0}), recoloured);  // colour is in the table
  EXPECT_TRUE(rebuilt(recoloured));
  ++mesh.arrays[0].revision;
  const auto b = table(test::slabTf(1.0, {1, 0, 0}), newValues);
  EXPECT_TRUE(rebuilt(newValues));
  EXPECT_EQ(b.texture.id(), texture);  // refilled, not remade
  EXPECT_EQ(b.table.knots(), ppi::PreintegrationTable(test::slabTf(1.0, {1, 0, 0}), range.lo, range.hi, longest)
                                 .knots());  // the knots the shader gets
  // the scalar axis is in the key: preint-whole's uniform axis is another table
  FrameStats uniform;
  const auto c = tables.preintegration(mesh, 0, test::slabTf(1.0, {1, 0, 0}), ppi::ScalarAxis::Uniform, uniform);
  EXPECT_TRUE(rebuilt(uniform));
  EXPECT_EQ(c.table.knots().size(), 2u);
}

// A frame of an interaction (mayLag) after a build slower than a frame: it draws with the
// last table, marked "tf tables pending", while the new one builds; a frame that may not
// lag waits for it and holds the new function's table.
TEST_P(IntegrationTablesGLTest, AFrameThatMayLagDrawsWithTheLastTableWhileTheNextBuilds) {
  TetMesh mesh = test::unitCube(2);
  IntegrationTables tables(kOwner);
  const TransferFunction tf = test::slabTf(), red = test::slabTf(1.0, {1, 0, 0});
  FrameStats first, lagging, exact;
  const auto a = tables.preintegration(mesh, 0, tf, ppi::ScalarAxis::Adapted, first, /*mayLag=*/true);  // nothing yet: built here
  double seconds = 0;
  for (const auto& [name, s] : first.phases)
    if (name == "preint table") seconds = s;
  if (seconds <= 1.0 / 30.0) GTEST_SKIP() << "the table built in " << seconds << " s, within a frame: no lag";
  const auto texels = [&](const IntegrationTables::Preintegration& p, std::size_t n) {
    std::vector<glm::vec4> t(n);
    glGetTextureImage(p.texture.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(n * sizeof(glm::vec4)), t.data());
    return t;
  };
  const ScalarRange range = mesh.range(0);
  double longest = 0;
  for (const Tet& t : mesh.tets)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        longest = std::max(longest, double(glm::distance(mesh.positions[t[i]], mesh.positions[t[j]])));
  const ppi::PreintegrationTable old(tf, range.lo, range.hi, longest), now(red, range.lo, range.hi, longest);
  const std::size_t n = old.texels().size();
  EXPECT_EQ(texels(a, n), old.texels());

  const auto b = tables.preintegration(mesh, 0, red, ppi::ScalarAxis::Adapted, lagging, /*mayLag=*/true);
  EXPECT_EQ(test::counter(lagging, counter::kTfTablesPending), 1.0);
  EXPECT_EQ(texels(b, n), old.texels());  // the last table, while the red one builds

  const auto c = tables.preintegration(mesh, 0, red, ppi::ScalarAxis::Adapted, exact, /*mayLag=*/false);
  for (const auto& [name, value] : exact.counters) EXPECT_NE(name, counter::kTfTablesPending);
  EXPECT_EQ(texels(c, n), now.texels());
}

PTVR_INSTANTIATE_BACKENDS(IntegrationTablesGLTest);

}  // namespace
}  // namespace ptvr
