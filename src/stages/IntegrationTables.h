#pragma once
// The integration tables as textures (integration/): the 512² Ψ table of partial
// pre-integration (ppi::PsiTable; R32F, linear, clamped), made once on first use, and the
// classic (s_front, s_back, length) pre-integration table of the scene's transfer
// function (ppi::PreintegrationTable; RGBA32F 3D, linear, clamped) over the range of the
// mapped array and the mesh's longest edge, which bounds every segment through a cell.
// The pre-integration table is rebuilt when the transfer function (node x, colour,
// opacity, unit distance), the mesh, the array or its values change; the longest edge is
// measured once per mesh. A frame that may lag (Scene::interactive) draws with the last
// table while a rebuild that took longer than a frame runs on a thread of its own
// (stages/BackgroundBuild.h; counter "tf tables pending").

#include <cstddef>
#include <memory>

#include <glm/vec4.hpp>

#include "core/TetMesh.h"
#include "core/TransferFunction.h"
#include "gl/Handles.h"
#include "integration/PreintegrationTable.h"
#include "render/FrameStats.h"
#include "stages/BackgroundBuild.h"
#include "stages/MeshKey.h"
#include "stages/StageCache.h"
#include "stages/StageOwner.h"

namespace ptvr {

class IntegrationTables {
public:
  explicit IntegrationTables(StageOwner owner) : owner_(std::move(owner)) {}

  // The Ψ table texture.
  const GLTexture& psi();

  struct Preintegration {
    const GLTexture& texture;
    // The table the texture holds: its shaderAxes() (uPreintAxes) and knots (uPreintKnots).
    const ppi::PreintegrationTable& table;
  };
  // The pre-integration table of `tf` for this mesh and array, on scalar axis `axis`. A
  // rebuild is timed as the phase "preint table" (stages/Phase.h) and named in a note.
  Preintegration preintegration(const TetMesh& mesh, std::size_t array, const TransferFunction& tf,
                                ppi::ScalarAxis axis, FrameStats& stats, bool mayLag = false);

  // Storage this stage holds on the GPU, in bytes.
  std::size_t bytes() const;

private:
  struct PreintKey {
    ValuesKey values;
    TransferFunction tf;  // compared by nodes (x, rgb, opacity) and unit distance
    ppi::ScalarAxis axis;
    bool operator==(const PreintKey& o) const;
  };
  using Table = std::shared_ptr<const ppi::PreintegrationTable>;
  void upload(const ppi::PreintegrationTable& t);

  StageOwner owner_;
  StageCache<std::monostate, GLTexture> psi_;
  StageCache<MeshKey, double> longestEdge_;
  BackgroundBuild<PreintKey, Table> preint_;
  Table uploaded_;                    // the table `preintTexture_` holds
  GLTexture preintTexture_;           // made with the first table, refilled after
};

}  // namespace ptvr
