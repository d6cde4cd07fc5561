#version 450 core
// "--projection compute|cpu": draws the cell records (hapt_records.glsl) as plain
// triangles, two per cell: the strip v0 v1 v2 v3 as the triangles (v0, v1, v2) and
// (v2, v1, v3), the order and winding of the geometry stage's strip. Indexed
// (HAPT_INDEXED_CORNERS, the default) each corner is one vertex, 4 a cell; otherwise six
// vertices a cell. Each vertex carries the cell's flat data, so hapt.frag sees what
// hapt_exact.geom gives it; with HAPT_RECORD_FETCH (profiling) only the record's index,
// and hapt.frag reads the rest.
#include "bindings.glsl"
#include "hapt_iso.glsl"
#include "hapt_view.glsl"
#include "hapt_records.glsl"

layout(std430, binding = PTVR_BINDING_SSBO_CELL_RECORDS) readonly buffer Records { vec4 records[]; };

#ifdef HAPT_RECORD_FETCH
flat out uint gRecord;  // hapt.frag reads the cell's flat data from its record
#else
flat out vec4 gPlane[4];
flat out vec4 gScalar;
#if HAPT_ISO_NORMALS
flat out vec3 gGradient[4];
#endif
#if HAPT_ISO_COUNT > 0
flat out vec4 gFaceValue;
flat out uint gConstantFaces;
#endif
#endif

#ifdef HAPT_INDEXED_CORNERS
// Indexed (hapt/CellProjection.cpp's index buffer 4c + {0, 1, 2, 2, 1, 3}): vertex 4c + k
// is corner k of record c, each shaded once.
void main() {
  uint r = uint(gl_VertexID >> 2) * uint(HAPT_RECORD_STRIDE);
  int corner = gl_VertexID & 3;
#else
const int kCorner[6] = int[6](0, 1, 2, 2, 1, 3);

void main() {
  uint r = uint(gl_VertexID / 6) * uint(HAPT_RECORD_STRIDE);
  int corner = kCorner[gl_VertexID % 6];
#endif
  vec4 pair = records[r + uint(corner >> 1)];
  vec2 q = (corner & 1) == 0 ? pair.xy : pair.zw;
  gl_Position = haptOnRay(vec3(q, -1.0));
#ifdef HAPT_RECORD_FETCH
  gRecord = r;
#else
  for (int f = 0; f < 4; ++f) gPlane[f] = records[r + 2u + uint(f)];
  gScalar = records[r + 6u];
#if HAPT_ISO_COUNT > 0
  gFaceValue = records[r + 7u];
  gConstantFaces = floatBitsToUint(records[r + 8u].x);
#endif
#if HAPT_ISO_NORMALS
  for (int f = 0; f < 4; ++f) gGradient[f] = records[r + 9u + uint(f)].xyz;
#endif
#endif
}
