#include "render/Renderer.h"

#include "hapt/HaptRenderer.h"
#include "reference/ReferenceRenderer.h"

namespace ptvr {

void registerBuiltinRenderers() {
  RendererRegistry::instance().add(
      "reference", "exact CPU ray caster through the tetrahedra (slow; the accuracy reference)",
      makeReferenceRenderer);
  RendererRegistry::instance().add(
      "hapt", "projected tetrahedra on the GPU (HAPT), exact segments (the default)",
      makeHaptRenderer, /*defaultSorter=*/HaptConfig{}.sorter,
      {{"interp", {"exact", "hapt"}, "exact ray-tet segment per pixel, or HAPT's interpolation"},
       {"integrate", {"ppi", "table", "preint", "linear"},
        "partial pre-integration (Psi in the shader), a Psi table, the classic "
        "(front, back, length) pre-integration table, or average tau"},
       {"cull", {"on", "off"},
        "leave out cells whose scalar range has zero opacity (empty-space culling), or not"}});
}

}  // namespace ptvr
