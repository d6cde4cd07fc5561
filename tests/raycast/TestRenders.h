#pragma once
// The two renderers the raycast tests compare, each at 2 threads: raycast (early
// termination at `maxOpacity`, 1: off) and the exact reference.
#include "core/Image.h"
#include "raycast/RaycastRenderer.h"
#include "reference/ReferenceRenderer.h"
#include "render/FrameStats.h"
#include "render/Scene.h"

namespace ptvr::test {

inline ImageRGBA raycast(const Scene& s, float maxOpacity = 1.f, FrameStats* statsOut = nullptr) {
  RaycastRenderer r({.maxOpacity = maxOpacity, .threads = 2});
  FrameStats stats;
  ImageRGBA img = r.render(s, stats);
  if (statsOut) *statsOut = stats;
  return img;
}

inline ImageRGBA reference(const Scene& s) {
  RendererOptions options;
  options.threads = 2;
  FrameStats stats;
  return ReferenceRenderer(options).render(s, stats);
}

}  // namespace ptvr::test
