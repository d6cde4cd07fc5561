#include "renderers/Builtin.h"

#include "hapt/HaptParams.h"
#include "raycast/RaycastParams.h"
#include "reference/ReferenceRenderer.h"
#include "renderers/DefaultChoice.h"
#include "render/Renderer.h"

namespace ptvr {

void registerBuiltinRenderers() {
  RendererRegistry::instance().add(
      "reference", "exact CPU ray caster through the tetrahedra (slow; the accuracy reference)",
      makeReferenceRenderer);
  RendererRegistry::instance().add(
      "hapt", "projected tetrahedra on the GPU (HAPT), exact segments (auto's choice on a GPU)",
      makeHaptRenderer, /*defaultSorter=*/HaptConfig{}.sorter, haptParams());
  RendererRegistry::instance().add(
      "raycast", "VF-Ray: exact ray casting through the cells, on the CPU (float, Embree entries; auto's "
      "choice where GL is a software rasterizer)",
      makeRaycastRenderer, /*defaultSorter=*/{}, raycastParams());
  RendererRegistry::instance().setChooser(chooseDefaultRenderer);
}

}  // namespace ptvr
