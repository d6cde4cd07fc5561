#include "stages/IntegrationTables.h"

#include <algorithm>
#include <string>

#include <glm/geometric.hpp>

#include "gl/Debug.h"
#include "integration/PartialPreintegration.h"
#include "render/Counters.h"
#include "stages/Phase.h"

namespace ptvr {

namespace {

constexpr int kPsiTableSize = 512;

// Linear filtering, clamped at the edges: the tables are sampled between texel centres
// and never beyond their axes' ends.
void setLinearClamped(const GLTexture& texture, std::initializer_list<GLenum> wraps) {
  glTextureParameteri(texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : wraps) glTextureParameteri(texture.id(), wrap, GL_CLAMP_TO_EDGE);
}

// The longest edge of any cell: no segment through a cell is longer.
double longestEdge(const TetMesh& mesh) {
  double longest = 0.0;
  for (const Tet& t : mesh.tets)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        longest = std::max(longest, double(glm::distance(mesh.positions[t[a]], mesh.positions[t[b]])));
  return longest;
}

}  // namespace

const GLTexture& IntegrationTables::psi() {
  return psi_.get({}, [&] {
    const ppi::PsiTable table(kPsiTableSize);
    GLTexture texture = GLTexture::create(GL_TEXTURE_2D);
    glTextureStorage2D(texture.id(), 1, GL_R32F, table.size(), table.size());
    glTextureSubImage2D(texture.id(), 0, 0, 0, table.size(), table.size(), GL_RED, GL_FLOAT,
                        table.values().data());
    setLinearClamped(texture, {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T});
    labelObject(GL_TEXTURE, texture.id(), owner_.label + " psi table");
    return texture;
  });
}

bool IntegrationTables::PreintKey::operator==(const PreintKey& o) const {
  return values == o.values && axis == o.axis && tf.unitDistance() == o.tf.unitDistance() && tf.nodes() == o.tf.nodes();
}

void IntegrationTables::upload(const ppi::PreintegrationTable& t) {
  if (!preintTexture_) {
    preintTexture_ = GLTexture::create(GL_TEXTURE_3D);
    glTextureStorage3D(preintTexture_.id(), 1, GL_RGBA32F, t.scalarSamples(), t.scalarSamples(),
                       t.lengthSamples());
    setLinearClamped(preintTexture_, {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R});
    labelObject(GL_TEXTURE, preintTexture_.id(), owner_.label + " preintegration table");
  }
  glTextureSubImage3D(preintTexture_.id(), 0, 0, 0, 0, t.scalarSamples(), t.scalarSamples(),
                      t.lengthSamples(), GL_RGBA, GL_FLOAT, t.texels().data());
}

IntegrationTables::Preintegration IntegrationTables::preintegration(const TetMesh& mesh,
                                                                    std::size_t array,
                                                                    const TransferFunction& tf,
                                                                    ppi::ScalarAxis axis, FrameStats& stats,
                                                                    bool mayLag) {
  const PreintKey key{valuesKey(mesh, array), tf, axis};
  if (preint_.holds(key)) return {preintTexture_, *uploaded_};
  // The data's range (clamping a scalar onto a narrower table would change the segment)
  // and the longest edge (the longest segment through any tet), here on the render
  // thread; the job gets copies of them and of the transfer function.
  const bool noValues = mesh.arrays[array].values.empty();
  const ScalarRange range = mesh.range(array);
  const double smin = noValues ? 0.0 : double(range.lo);
  double smax = noValues ? 1.0 : double(range.hi);
  if (!(smax > smin)) smax = smin + 1.0;
  const double edge = std::max(longestEdge_.get(meshKey(mesh), [&] { return longestEdge(mesh); }), 1e-30);
  const auto make = [tf, smin, smax, edge, axis] {
    ppi::PreintegrationTableConfig config;
    config.scalarAxis = axis;
    return Table(std::make_shared<const ppi::PreintegrationTable>(tf, smin, smax, edge, config));
  };
  const auto got = timePhase(stats, "preint table", [&] {
    const auto r = preint_.get(key, make, mayLag);
    return std::pair<Table, bool>(r.value, r.current);
  });
  const Table& table = got.first;
  if (!got.second) stats.setCounter(counter::kTfTablesPending, 1.0);
  if (table != uploaded_) {
    upload(*table);
    uploaded_ = table;
    stats.notes.push_back("preint table: " + std::to_string(table->scalarSamples()) + "x" +
                          std::to_string(table->scalarSamples()) + "x" + std::to_string(table->lengthSamples()) +
                          " RGBA32F rebuilt in " + std::to_string(table->buildSeconds()) + " s");
  }
  return {preintTexture_, *table};
}

std::size_t IntegrationTables::bytes() const {
  return (psi_.has() ? std::size_t(kPsiTableSize) * kPsiTableSize * sizeof(float) : 0) +
         (uploaded_ ? uploaded_->bytes() : 0);
}

}  // namespace ptvr
