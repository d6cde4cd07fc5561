#pragma once
// The HAPT renderer ("--renderer hapt"): projected tetrahedra in one draw call
// (Maximo, Marroquim & Farias, EuroVis 2010), with exact segments. A frame is the
// pipeline of the stages (src/stages/, each keyed by what it depends on), every phase
// named and timed (stages/Phase.h):
//   "upload"    stages/MeshUpload: positions (float offsets from the mesh origin), cells
//               and scalars once per mesh and array; a new time step (PointArray::revision)
//               only the scalars, double-buffered; the vertex gradients once per mesh,
//               array and revision, for lit iso-surfaces only. stages/SceneUniforms: the
//               transfer function and the iso-surfaces as uniform blocks.
//   "cull"      stages/VisibleSet (HaptConfig::cull, on by default): empty-space culling
//               (culling/EmptySpaceCulling.h) leaves out the cells whose scalar range has
//               zero opacity and holds no iso-value (volume off: every cell that holds
//               none), frustum culling (culling/FrustumCulling.h) the blocks of 256 cells
//               outside the view. The cells left out contribute nothing: same image.
//   "sort"      stages/OrderStage: the sorter (sort/Sorter.h, RendererOptions::sorter,
//               default "radix") is created once and prepared once per mesh; no re-sort
//               while the SortView and the visible set's version stay the same. A sorter
//               whose order stays on the GPU (bitonic) is drawn from directly; the
//               others' order is uploaded. MPVONC sorts all cells and the culled ones are
//               dropped after (see OrderStage.h).
//   "draw"      the program of the shader variant (hapt/HaptVariant.h,
//               stages/ProgramCache), the integration tables (stages/IntegrationTables:
//               Ψ, or the pre-integration table, its rebuild timed as "preint table"),
//               and the draw (hapt/HaptDraw.h), glFinish'ed:
//                 vertex stage: one point per cell in sorted order       (shaders/hapt.vert)
//                 geometry stage: classify, emit the silhouette or fan   (hapt_exact.geom,
//                                                                         hapt_fan.geom)
//                 fragment stage: split at TF breakpoints, partial
//                 pre-integration, premultiplied back-to-front `over`    (shaders/hapt.frag)
//   "readback"  the RGBA32F framebuffer (a brick's frame: only Scene::region's pixels).
//
// Iso-surfaces (Scene::isoSurfaces, core/IsoSurface.h): the segment stops at each
// iso-value it crosses, in ray order, and the shaded surface is composited between the
// volume pieces (shaders/hapt.frag). The count is compiled into the variant
// (HAPT_ISO_COUNT); a scene without iso-values gets the plain variant, binds no gradients
// and computes none. Scene::volume false: variant HAPT_NO_VOLUME, the surfaces alone.
// Headlight: at the eye (parallel projection: toEye = toLight = the reversed view
// direction); a point light is taken to eye space.
//
// Counters (render/Counters.h), set by the stages that do the work: "scalar bytes
// uploaded", "iso surfaces", "gradient bytes uploaded" (MeshUpload, SceneUniforms);
// "cells culled" (empty space), "cells outside the view" (frustum), "cells drawn"
// (VisibleSet); "cells sorted" (when it sorted), "sorter prepares" (1 on a frame that ran
// prepare(), else 0), "order bytes uploaded" (0 when the order stays on the GPU or was
// reused), "sort skipped" (1 when the last order was reused or there was nothing to sort)
// (OrderStage); "tets" and "gpu bytes" (the renderer). A note names the shader variant
// ("... iso N", "... no-volume"), another the GL device ("gl device: vendor / renderer /
// version").
#include <cstddef>
#include <memory>
#include <string>

#include "render/Renderer.h"

namespace ptvr {

// How the segment through a cell reaches the fragment stage (`--interp`).
enum class HaptInterpolation {
  Exact,  // silhouette only (1–2 triangles); each fragment clips its own ray against the
          // tet's planes: exact under perspective, handles cells crossing the near plane
  Hapt,   // HAPT's fan of 1–4 triangles with (s_f, s_b, l) interpolated in screen space:
          // exact for orthographic views only; cells crossing the near plane take the
          // Exact path (clipped per fragment), so none is dropped
};
// How each linear piece of a segment is integrated (`--integrate`).
enum class HaptIntegration {
  Ppi,       // partial pre-integration, Ψ in closed form in the shader (exact)
  PsiTable,  // partial pre-integration, Ψ from a 512² table texture (HAPT_PSI_TABLE)
  Linear,    // average τ over the piece (HAPT_INTEGRATE_LINEAR)
  Preint,    // the classic (s_f, s_b, l) pre-integration table of the scene's transfer
             // function on its adapted scalar axis, one 3D fetch per piece between
             // breakpoints (HAPT_PREINT_TABLE; integration/PreintegrationTable.h)
  PreintWhole,  // the same table on the uniform scalar axis, one fetch per segment across
                // breakpoints (HAPT_PREINT_TABLE HAPT_PREINT_WHOLE): faster, off by up to
                // 3e-2 on a narrow transfer-function peak
};

// Where the cells are projected (`--projection`). Every path classifies the same way and
// gives the fragment stage the same data (hapt/CellProjection.h says how far the images
// agree).
enum class HaptProjection {
  Gs,       // one point per cell; the geometry stage projects it and emits its triangles
  Compute,  // a compute pass projects the cells into records in drawing order, and a
            // plain triangle draw reads them (shaders/hapt_project.comp, hapt_cells.vert)
  Cpu,      // the same records projected on the CPU threads (hapt/CpuProjection.h) and
            // uploaded
};

struct HaptConfig {
  std::string backend = "egl";  // egl | osmesa
  std::string sorter = "radix";
  bool debug = false;           // KHR_debug output
  HaptInterpolation interpolation = HaptInterpolation::Exact;
  HaptIntegration integration = HaptIntegration::Ppi;
  // Profiling only: the fragment stage writes a constant, so a frame costs what the
  // vertex and geometry stages, rasterisation and blending cost (`ptvr_hapt_bench`).
  bool constantFragment = false;
  // Profiling only: the geometry stage fetches positions, scalars and cells through
  // texture buffers (texelFetch) instead of shader storage buffers (`ptvr_hapt_bench
  // fetch=texbuffer`); the same buffers back both.
  bool textureBuffers = false;
  // Empty-space and frustum culling on the CPU (params "cull" = "on" | "off").
  bool cull = true;
  HaptProjection projection = HaptProjection::Gs;
  // "--projection compute|cpu": at most this many cells are projected and drawn at a time
  // (hapt/CellProjection.h); tests make it small to cross chunk boundaries.
  std::size_t projectionChunkCells = std::size_t(1) << 18;
  // "--projection compute|cpu", profiling: the fragment stage gets the cell's flat data
  // as varyings (false) or reads it from its record (true: one flat index a triangle
  // instead of 20–45 floats, but 7–13 vec4 loads a fragment); the corners are drawn
  // indexed (4 vertices a cell) or as 6 vertices. The defaults are the faster of each
  // pair on llvmpipe (bench/README.md, "The record draw"); a GPU may differ
  // (ptvr_hapt_bench draw=all measures them).
  bool recordFetch = false;
  bool indexedCorners = true;
};

class HaptRenderer : public Renderer {
public:
  explicit HaptRenderer(HaptConfig config = {});
  ~HaptRenderer() override;
  std::string name() const override { return "hapt"; }
  ImageRGBA render(const Scene& scene, FrameStats& stats) override;

private:
  struct Gpu;
  HaptConfig config_;
  std::unique_ptr<Gpu> gpu_;
};

}  // namespace ptvr
