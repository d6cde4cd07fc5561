#version 450 core
// Test-only: runs shaders/iso_shade.glsl on a table of inputs (one case per vertex, drawn
// as points with rasterisation off) for tests/hapt/HaptIsoGLTest.cpp. It borrows the
// scratch (input) and keys (output) binding points, like hapt_test.vert.
// Per case, five vec4 in: (colour, opacity), (ambient, diffuse, specular, shininess),
// gradient, toEye, toLight; and (s0, s1, value, 0) for isoCrossed. Out: the shaded colour
// and (crossed ? 1 : 0, 0, 0, 0).
#include "bindings.glsl"
#include "iso_shade.glsl"

layout(std430, binding = PTVR_BINDING_SSBO_SCRATCH) readonly buffer Inputs { vec4 cases[]; };
layout(std430, binding = PTVR_BINDING_SSBO_KEYS) writeonly buffer Outputs { vec4 result[]; };

void main() {
  int i = 6 * gl_VertexID;
  vec4 colour = cases[i], material = cases[i + 1], crossing = cases[i + 5];
  result[2 * gl_VertexID] =
      isoShade(colour.rgb, colour.a, material, cases[i + 2].xyz, cases[i + 3].xyz, cases[i + 4].xyz);
  result[2 * gl_VertexID + 1] =
      vec4(isoCrossed(crossing.x, crossing.y, crossing.z) ? 1.0 : 0.0, 0.0, 0.0, 0.0);
  gl_Position = vec4(0.0);
}
