#pragma once
// The parameters `--renderer raycast` takes (RendererOptions::params: device,
// max-opacity), declared once beside their parse into RaycastConfig, as hapt/HaptParams.
#include <memory>
#include <string>
#include <string_view>

#include "render/Renderer.h"
#include "render/RendererParams.h"

namespace ptvr {

enum class RaycastDevice {
  Cpu,   // OpenMP threads over 16×16 tiles, the float walk of raycast/RayWalk.h
  Gpu,   // GL compute, shaders/raycast_walk.comp (raycast/GlWalk.h)
  Auto,  // cpu where GL is a software rasterizer or absent (measured: bench/README.md), else gpu
};

enum class RaycastKernel { Best, Avx2, Sse2, OmpSimd, OneRay };

struct RaycastConfig {
  RaycastDevice device = RaycastDevice::Cpu;
  // Early ray termination: a ray stops once its opacity reaches this; 1 walks every ray
  // to its end (or to a transmittance of exactly 0). 0.999, not 0.99: at 0.99 the Kuhn
  // 55³ grid at 512² (default transfer function) is RMSE 0.0032 off the reference, over
  // the 0.002 the renderer must keep; 0.999 gives 2.7e-4 for 11–19% more time than 0.99
  // (bench/README.md, "raycast").
  float maxOpacity = 0.999f;
  // Empty-space skipping: where the cull leaves cells out, rays walk only the visible
  // cells and are re-entered by Embree past each run of culled ones (WalkMesh::visiblePart)
  // instead of stepping through them; rebuilt with each cull.
  bool skipEmpty = true;
  int threads = 0;  // 0 = OpenMP default
  std::string backend = "egl";  // the GL backend of --device gpu
  bool debug = false;           // KHR_debug output for that context
  // How rays are walked, to measure the kernels against each other (ptvr_raycast_bench):
  // Best, Avx2, Sse2, OmpSimd: in SIMD packets of 8 (raycast/PacketWalk.h) with that step
  // kernel; OneRay: one ray at a time (RayWalk::trace). Scenes with iso-surfaces and
  // meshes past the packets' limits always take OneRay.
  RaycastKernel kernel = RaycastKernel::Best;
};

const RendererParams& raycastParams();
std::string_view valueName(RaycastDevice device);

// `options` as a RaycastConfig. Throws Error naming the option at fault (checkParams).
RaycastConfig raycastConfig(const RendererOptions& options);

// The registry's factory for "raycast".
std::unique_ptr<Renderer> makeRaycastRenderer(const RendererOptions& options);

}  // namespace ptvr
