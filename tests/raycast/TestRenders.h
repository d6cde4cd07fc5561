#pragma once
// The two renderers the raycast tests compare, each at 2 threads: raycast (early
// termination at `maxOpacity`, 1: off) and the exact reference. The tests built with
// PTVR_RAYCAST_TEST_GPU (raycast_gpu_test) run raycast's GL compute backend (--device gpu,
// EGL) instead of its CPU backend, against the same reference with the same bounds; one
// renderer per early-termination setting is kept, so each shader variant compiles once.
#include <map>
#include <memory>

#include "core/Image.h"
#include "raycast/RaycastRenderer.h"
#include "reference/ReferenceRenderer.h"
#include "render/FrameStats.h"
#include "render/Scene.h"

namespace ptvr::test {

#ifdef PTVR_RAYCAST_TEST_GPU
inline constexpr RaycastDevice kRaycastTestDevice = RaycastDevice::Gpu;
#else
inline constexpr RaycastDevice kRaycastTestDevice = RaycastDevice::Cpu;
#endif

inline ImageRGBA raycast(const Scene& s, float maxOpacity = 1.f, FrameStats* statsOut = nullptr) {
  // Never destroyed: at exit the GL libraries may be torn down before static objects are,
  // and a GL renderer's destructor makes its context current.
  static auto* renderers = new std::map<float, std::unique_ptr<RaycastRenderer>>;
  auto& r = (*renderers)[maxOpacity];
  if (!r) r = std::make_unique<RaycastRenderer>(RaycastConfig{.device = kRaycastTestDevice, .maxOpacity = maxOpacity, .threads = 2});
  FrameStats stats;
  ImageRGBA img = r->render(s, stats);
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
