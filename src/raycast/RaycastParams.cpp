#include "raycast/RaycastParams.h"

#include <cstdlib>

#include "raycast/RaycastRenderer.h"

namespace ptvr {

namespace {

constexpr const char* kDevice = "device";
constexpr const char* kMaxOpacity = "max-opacity";
constexpr const char* kSkipEmpty = "skip-empty";

}  // namespace

const RendererParams& raycastParams() {
  static const RendererParams declared = {
      {kDevice, {"auto", "cpu", "gpu"}, "auto",
       "where the walk runs: cpu (OpenMP tiles of float rays in SIMD packets), gpu (GL "
       "compute, one invocation per pixel; the entries still come from Embree on the CPU) "
       "or auto (cpu where GL is a software rasterizer such as llvmpipe, or absent, where "
       "it measured faster; gpu otherwise)"},
      // The values are the ones the bench measures; the default is RaycastConfig's.
      {kMaxOpacity, {"0.999", "0.99", "0.95", "1"}, "0.999",
       "early ray termination: a ray stops once its opacity reaches this (1: never)"},
      {kSkipEmpty, {"on", "off"}, "on",
       "empty-space skipping: on walks only the cells the transfer function leaves visible, "
       "re-entering past each run of culled cells through Embree (rebuilt when the cull "
       "changes); off steps through culled cells without integrating them"},
  };
  return declared;
}

RaycastConfig raycastConfig(const RendererOptions& options) {
  checkParams("raycast", raycastParams(), options.params);
  RaycastConfig config;
  config.threads = options.threads;
  config.backend = options.backend;
  const std::string device = paramValue("raycast", raycastParams(), options.params, kDevice);
  config.device = device == "cpu" ? RaycastDevice::Cpu : device == "gpu" ? RaycastDevice::Gpu : RaycastDevice::Auto;
  config.skipEmpty = paramValue("raycast", raycastParams(), options.params, kSkipEmpty) == "on";
  config.maxOpacity =
      std::strtof(paramValue("raycast", raycastParams(), options.params, kMaxOpacity).c_str(), nullptr);
  return config;
}

std::string_view valueName(RaycastDevice device) {
  return device == RaycastDevice::Cpu ? "cpu" : device == RaycastDevice::Gpu ? "gpu" : "auto";
}

std::unique_ptr<Renderer> makeRaycastRenderer(const RendererOptions& options) {
  return std::make_unique<RaycastRenderer>(raycastConfig(options));
}

}  // namespace ptvr
