#pragma once
// Which GL device a backend opens, asked once: what `--renderer auto` and raycast's
// `--device auto` decide by (a software rasterizer runs the CPU paths faster).
#include <string>

namespace ptvr {

// The GL_RENDERER string of a context of `backend` ("" when none can be made), probed
// once per backend and process.
std::string probeGlRenderer(const std::string& backend);

// True for Mesa's software rasterizers (llvmpipe, softpipe, swrast).
bool isSoftwareRasterizer(const std::string& glRenderer);

// What a backend's GL device is, for the choices made by it.
struct GlDevice {
  std::string renderer;  // GL_RENDERER; "OSMesa" for that backend; "" when none could be opened
  bool software = true;  // a software rasterizer, OSMesa, or no GL at all
  std::string words;     // "GL is <renderer>", or "no GL device could be opened (<backend>)"
};
GlDevice probeGlDevice(const std::string& backend);

}  // namespace ptvr
