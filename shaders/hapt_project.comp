#version 450 core
// "--projection compute": the exact path's projection (hapt_cell.glsl, the code the
// geometry stage runs) of the cells order[uFirst .. uFirst + uCount), one invocation per
// cell, each writing its record (hapt_records.glsl) at its place in the order, so that
// hapt_cells.vert draws plain triangles in visibility order.
#ifndef HAPT_EXACT
#error hapt_project.comp projects the exact path only (HAPT_EXACT)
#endif
layout(local_size_x = 64) in;

#include "hapt_cell.glsl"
#include "hapt_records.glsl"

layout(std430, binding = PTVR_BINDING_SSBO_ORDER) readonly buffer Order { uint order[]; };
layout(std430, binding = PTVR_BINDING_SSBO_CELL_RECORDS) writeonly buffer Records { vec4 records[]; };

uniform uint uFirst;  // the chunk's first position in the order
uniform uint uCount;  // cells in the chunk

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= uCount) return;
  vec2 strip[4];
  int corners = haptExactStrip(order[uFirst + i], strip);
  if (corners == 0)
    for (int k = 0; k < 4; ++k) strip[k] = vec2(0.0);
  uint r = i * uint(HAPT_RECORD_STRIDE);
  records[r] = vec4(strip[0], strip[1]);
  records[r + 1u] = vec4(strip[2], strip[3]);
  for (int f = 0; f < 4; ++f) records[r + 2u + uint(f)] = cellPlane[f];
  records[r + 6u] = cellScalar;
#if HAPT_ISO_COUNT > 0
  records[r + 7u] = exactFaceValue;
  records[r + 8u] = vec4(uintBitsToFloat(exactConstantFaces), 0.0, 0.0, 0.0);
#endif
#if HAPT_ISO_NORMALS
  for (int f = 0; f < 4; ++f) records[r + 9u + uint(f)] = vec4(exactGradient[f], 0.0);
#endif
}
