#include "renderers/Builtin.h"

#include "hapt/HaptParams.h"
#include "raycast/RaycastParams.h"
#include "reference/ReferenceRenderer.h"
#include "render/Renderer.h"

namespace ptvr {

void registerBuiltinRenderers() {
  RendererRegistry::instance().add(
      "reference", "exact CPU ray caster through the tetrahedra (slow; the accuracy reference)",
      makeReferenceRenderer);
  RendererRegistry::instance().add(
      "hapt", "projected tetrahedra on the GPU (HAPT), exact segments (the default)",
      makeHaptRenderer, /*defaultSorter=*/HaptConfig{}.sorter, haptParams());
  RendererRegistry::instance().add(
      "raycast", "VF-Ray: exact ray casting through the cells, on the CPU (float, Embree entries)",
      makeRaycastRenderer, /*defaultSorter=*/{}, raycastParams());
}

}  // namespace ptvr
