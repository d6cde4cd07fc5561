#pragma once
// What `--renderer auto` (the default) draws with: the fastest renderer that meets the
// accuracy bar (RMSE <= 0.002, max <= 3/255 against the reference) on this GL device, as
// measured on the bench scenes (bench/README.md, "The default renderer"):
//   - options given that only one renderer takes decide (an explicit option always
//     wins): --sorter or a hapt parameter (--interp, --integrate, --cull, --projection)
//     mean hapt, a raycast parameter (--max-opacity, --device) means raycast;
//   - otherwise the GL device decides: a software rasterizer (llvmpipe, softpipe, swrast;
//     OSMesa always), or no GL at all, gets raycast, whose CPU walk was 4.5-6x faster than
//     VTK's PT mapper and 2.7-5.5x faster than hapt there; a GPU gets hapt, which runs
//     on it (raycast's GL compute walk, --device gpu, has not been measured against it
//     on a GPU: no GPU was lent to this work).
// The choice does not depend on the scene: every bench scene gave the same answer.
#include "gl/DeviceProbe.h"
#include "render/Renderer.h"

namespace ptvr {

// The chooser registered by registerBuiltinRenderers (RendererRegistry::setChooser).
// Throws Error when the options given belong to two renderers.
RendererChoice chooseDefaultRenderer(const RendererOptions& options);

}  // namespace ptvr
