#pragma once
// The scene as uniform blocks, uploaded every frame (a few hundred bytes): the transfer
// function as shaders/hapt_transfer.glsl reads it (std140 arrays of vec4 (x, τ, 0, 0)
// and (r, g, b, 0), τ = opacity / unit distance) and the iso-surfaces as hapt_iso.glsl
// reads them (std140 arrays of vec4 (v, 0, 0, 0) and (r, g, b, opacity)). Both counts
// are compiled into the shader variant, so a block is sized exactly and recreated only
// when its count changes.
#include <cstddef>
#include <span>
#include <vector>

#include "core/IsoSurface.h"
#include "core/TransferFunction.h"
#include "gl/BufferLimits.h"
#include "gl/Handles.h"
#include "render/FrameStats.h"
#include "stages/StageCache.h"
#include "stages/StageOwner.h"

namespace ptvr {

// The iso-surfaces as the shaders read them: sorted by value, ties in the scene's order
// (stable), so the fragment stage meets them in ray order.
std::vector<IsoSurface> sortedIsoSurfaces(const std::vector<IsoSurface>& surfaces);

// Their values in float, as the GPU compares them (stages/VisibleSet's iso test).
std::vector<float> isoValues(std::span<const IsoSurface> sorted);

class SceneUniforms {
public:
  explicit SceneUniforms(StageOwner owner) : owner_(std::move(owner)) {}

  // Uploads the transfer function; returns its node count (HAPT_NODE_COUNT; a function
  // without nodes is one transparent node). Throws Error when the block exceeds
  // GL_MAX_UNIFORM_BLOCK_SIZE.
  int uploadTransferFunction(const TransferFunction& tf, const BufferLimits& limits);
  // Uploads the sorted iso-surfaces (nothing when there are none) and sets the counter
  // "iso surfaces". Throws Error when the block exceeds GL_MAX_UNIFORM_BLOCK_SIZE.
  void uploadIsoSurfaces(std::span<const IsoSurface> sorted, const BufferLimits& limits,
                         FrameStats& stats);

  const GLBuffer& transferFunction() const { return transfer_.value(); }
  const GLBuffer& isoSurfaces() const { return iso_.value(); }
  std::size_t bytes() const;

private:
  StageOwner owner_;
  StageCache<std::size_t, GLBuffer> transfer_, iso_;  // keyed by their size in bytes
};

}  // namespace ptvr
