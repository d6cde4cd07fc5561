#include "raycast/RaycastParams.h"

#include <cstdlib>

#include "raycast/RaycastRenderer.h"

namespace ptvr {

namespace {

constexpr const char* kDevice = "device";
constexpr const char* kMaxOpacity = "max-opacity";

}  // namespace

const RendererParams& raycastParams() {
  static const RendererParams declared = {
      {kDevice, {"cpu"}, "cpu",
       "where the walk runs: cpu (OpenMP tiles of float rays, Embree entries); the GL "
       "compute backend is not built yet"},
      // The values are the ones the bench measures; the default is RaycastConfig's.
      {kMaxOpacity, {"0.999", "0.99", "0.95", "1"}, "0.999",
       "early ray termination: a ray stops once its opacity reaches this (1: never)"},
  };
  return declared;
}

RaycastConfig raycastConfig(const RendererOptions& options) {
  checkParams("raycast", raycastParams(), options.params);
  RaycastConfig config;
  config.threads = options.threads;
  config.maxOpacity =
      std::strtof(paramValue("raycast", raycastParams(), options.params, kMaxOpacity).c_str(), nullptr);
  return config;
}

std::unique_ptr<Renderer> makeRaycastRenderer(const RendererOptions& options) {
  return std::make_unique<RaycastRenderer>(raycastConfig(options));
}

}  // namespace ptvr
