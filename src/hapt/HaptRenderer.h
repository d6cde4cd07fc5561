#pragma once
// The HAPT renderer ("--renderer hapt"): projected tetrahedra in one draw call
// (Maximo, Marroquim & Farias, EuroVis 2010), with exact segments.
//   sort (sort/Sorter.h, RendererOptions::sorter, default "radix")
//   → vertex stage: one point per tet in sorted order            (shaders/hapt.vert)
//   → geometry stage: classify and emit the 1–4 triangle fan      (shaders/hapt.geom)
//   → fragment stage: split at TF breakpoints, partial
//     pre-integration, premultiplied back-to-front `over`         (shaders/hapt.frag)
//   → RGBA32F framebuffer → readback.
// Static data (positions as float offsets from the mesh origin, scalars, tets) is
// uploaded once per mesh and array; per frame only the order changes. The sorter is
// created once per renderer (createGpuResidentSorter) and prepared once per mesh. A
// sorter whose order stays on the GPU (bitonic) is drawn from directly: its
// glOrderBuffer() is the order SSBO, and nothing is read back or uploaded; the others'
// SortResult::order is uploaded each frame.
//
// Empty-space culling (HaptConfig::cull, on by default; hapt/EmptySpaceCulling.h): cells
// whose scalar range has zero opacity everywhere are left out before the sort and the
// draw. The per-cell min/max is computed once per mesh and array, the visible list once
// per opacity curve (node x and opacity; colour and unit distance do not matter), nothing
// per view. Only the visible cells are sorted (Sorter::sort with the subset) and drawn.
// The removed cells contribute nothing, so the image is the same; MPVONC treats them as
// absent (their faces become boundary), see MpvoncSorter's note on subsets.
// Frustum culling (same switch; hapt/FrustumCulling.h): per view, blocks of 256 cells
// (Morton order of centroids) whose bounding box lies outside the view frustum are left
// out of the sort and the draw too; a whole-mesh view loses nothing and pays O(blocks).
// No re-sort when nothing changed: while the SortView (eye, direction, parallel), the
// visible set and the mesh stay the same, the uploaded order is drawn again.
//
// A new time step on the same mesh and array (PointArray::revision changed) uploads only
// the scalars, double-buffered; positions, cells and the sorter's preparation stay.
//
// Iso-surfaces (Scene::isoSurfaces, core/IsoSurface.h): the segment stops at each
// iso-value it crosses, in ray order, and the shaded surface is composited between the
// volume pieces (shaders/hapt.frag). The count is compiled into the variant
// (HAPT_ISO_COUNT); a scene without iso-values gets the plain variant, binds no gradients
// and computes none. The vertex gradients (TetMesh::vertexGradients) go up once per mesh,
// array and revision. Scene::volume false: variant HAPT_NO_VOLUME, the surfaces alone.
// Culling keeps every cell whose range holds an iso-value (and, volume off, only those);
// the visible set is recomputed when the opacity curve, the iso-values or the volume
// switch change. Headlight: at the eye (parallel projection: toEye = toLight = the
// reversed view direction); a point light is taken to eye space.
//
// Phases: "upload", "cull" (ranges and visible list when they are stale), "sort" (the
// sorter's prepare() on a new mesh, sort(), the order upload), "draw" (glFinish'ed wall
// time), "readback".
// Counters: "tets", "gpu bytes", "sorter prepares" (1 on a frame that ran prepare(),
// else 0), "order bytes uploaded" (0 when the order stays on the GPU or was reused),
// "scalar bytes uploaded", "cells culled" (empty space), "cells outside the view" (frustum),
// "cells drawn", "sort skipped" (1 when the last order was reused or
// there was nothing to sort), "iso surfaces", "gradient bytes uploaded". A note names
// the shader variant ("... iso N", "... no-volume").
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
             // function, one 3D fetch per segment (HAPT_PREINT_TABLE; hapt/PreintegrationTable.h)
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
