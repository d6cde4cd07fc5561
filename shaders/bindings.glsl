// Binding points, declared once for every ptvr shader: `#include "bindings.glsl"`.
// Mirrored by src/gl/Bindings.h (same names without PTVR_BINDING_, same numbers);
// tests/gl/BindingsTest.cpp fails when the two disagree. Add a binding to both.

// Shader storage buffers (layout(std430, binding = ...) buffer)
#define PTVR_BINDING_SSBO_POSITIONS 0   // vertex positions, vec4 per vertex
#define PTVR_BINDING_SSBO_SCALARS 1     // the mapped scalar, float per vertex
#define PTVR_BINDING_SSBO_TETS 2        // vertex indices, uvec4 per tet
#define PTVR_BINDING_SSBO_ORDER 3       // tet indices in drawing (back-to-front) order
#define PTVR_BINDING_SSBO_KEYS 4        // sort keys
#define PTVR_BINDING_SSBO_SCRATCH 5     // sorter ping-pong / temporary storage
#define PTVR_BINDING_SSBO_COUNTERS 6    // per-frame counters (classes, triangles)
#define PTVR_BINDING_SSBO_GRADIENTS 7   // scalar gradient per vertex, vec4 (iso-surface normals)
#define PTVR_BINDING_SSBO_CELL_RECORDS 8  // projected cells in drawing order (hapt_records.glsl)
#define PTVR_BINDING_SSBO_RAYS 9        // raycast: per pixel its ray in the walk's space
#define PTVR_BINDING_SSBO_ENTRIES 10    // raycast: per pixel the range of its boundary entries
#define PTVR_BINDING_SSBO_ENTRY_LIST 11 // raycast: the entries (triangle, t), sorted by t per pixel
#define PTVR_BINDING_SSBO_IMAGE 12      // raycast: premultiplied colour per pixel
#define PTVR_BINDING_SSBO_VISIBLE 13    // raycast: one byte per cell, nonzero where it can contribute
#define PTVR_BINDING_SSBO_BOUNDARY 14   // raycast: the boundary triangles, their cells and slots

// Uniform buffers (layout(std140, binding = ...) uniform)
#define PTVR_BINDING_UBO_FRAME 0        // camera matrices, viewport, per-frame constants
#define PTVR_BINDING_UBO_PARAMS 1       // renderer / transfer-function parameters
#define PTVR_BINDING_UBO_ISO 2          // iso-surfaces: values (sorted), colours, opacities

// Texture units (layout(binding = ...) uniform sampler*)
#define PTVR_BINDING_TEX_TRANSFER 0     // transfer function, 1D RGBA (premultiplied colour, tau)
#define PTVR_BINDING_TEX_PSI 1          // partial pre-integration Psi table, 2D
#define PTVR_BINDING_TEX_IMAGE 2        // a previous pass's image (composite, display)
#define PTVR_BINDING_TEX_PREINT 3       // classic pre-integration table, 3D RGBA32F
#define PTVR_BINDING_TEX_POSITIONS 4    // HAPT_TEXTURE_BUFFERS: positions, RGBA32F buffer
#define PTVR_BINDING_TEX_SCALARS 5      // HAPT_TEXTURE_BUFFERS: scalars, R32F buffer
#define PTVR_BINDING_TEX_TETS 6         // HAPT_TEXTURE_BUFFERS: cells, RGBA32UI buffer
