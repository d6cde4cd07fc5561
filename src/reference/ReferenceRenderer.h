#pragma once
// The exact CPU reference renderer ("--renderer reference"): one ray per pixel centre
// through TetRayCaster, OpenMP over 16×16 image tiles. What `ptvr bench` measures the GL
// renderers against. Draws the scene's iso-surfaces (exact hit on each cell segment,
// barycentric vertex gradient, core/IsoSurface.h's shading) and honours Scene::volume.
#include <memory>
#include <string>

#include "render/Renderer.h"

namespace ptvr {

class ReferenceRenderer : public Renderer {
public:
  explicit ReferenceRenderer(RendererOptions options = {}) : options_(std::move(options)) {}
  std::string name() const override { return "reference"; }
  // Phases: "prepare" (BVH over the boundary), "trace". Counters: rays, cell segments,
  // pieces, boundary entries, boundary re-entries, walk fallbacks, walk step limits,
  // skipped entries, skipped boundary faces, iso hits.
  ImageRGBA render(const Scene& scene, FrameStats& stats) override;

private:
  RendererOptions options_;
};

std::unique_ptr<Renderer> makeReferenceRenderer(const RendererOptions& options);

}  // namespace ptvr
