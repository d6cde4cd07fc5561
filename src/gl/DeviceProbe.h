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

}  // namespace ptvr
