#include "gl/DeviceProbe.h"

#include <map>
#include <mutex>

#include "core/Error.h"
#include "gl/Context.h"

namespace ptvr {

std::string probeGlRenderer(const std::string& backend) {
  static std::mutex mutex;
  static std::map<std::string, std::string> probed;
  const std::lock_guard<std::mutex> lock(mutex);
  if (const auto it = probed.find(backend); it != probed.end()) return it->second;
  std::string renderer;
  try {
    renderer = createHeadlessContext(backend)->info().renderer;
  } catch (const Error&) {
    // No usable GL here: the CPU renderers still work, and the choice says so.
  }
  return probed[backend] = renderer;
}

GlDevice probeGlDevice(const std::string& backend) {
  GlDevice d;
  d.renderer = backend == "osmesa" ? std::string("OSMesa") : probeGlRenderer(backend);
  d.software = backend == "osmesa" || d.renderer.empty() || isSoftwareRasterizer(d.renderer);
  d.words = d.renderer.empty() ? "no GL device could be opened (" + backend + ")" : "GL is " + d.renderer;
  return d;
}

bool isSoftwareRasterizer(const std::string& glRenderer) {
  for (const char* name : {"llvmpipe", "softpipe", "swrast"})
    if (glRenderer.find(name) != std::string::npos) return true;
  return false;
}

}  // namespace ptvr
