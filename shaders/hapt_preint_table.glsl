// The classic pre-integration table: one trilinear fetch gives the premultiplied colour
// and opacity of a segment from its front scalar, back scalar and length. Mirrors
// ptvr::ppi::PreintegrationTable::lookup (src/integration/PreintegrationTable.{h,cpp}), which
// also documents the axes and builds the table (an RGBA32F 3D texture: x = s_front,
// y = s_back, z = length axis; linear filtering, clamp to edge).
//
// Variant: HAPT_PREINT_AXIS picks the length axis (0 linear, 1 sqrt, 2 log; LengthAxis).

#include "bindings.glsl"
#ifndef HAPT_PREINT_AXIS
#define HAPT_PREINT_AXIS 2
#endif

layout(binding = PTVR_BINDING_TEX_PREINT) uniform sampler3D uPreintTable;
// PreintegrationTable::shaderAxes(): (smin, 1/(smax − smin), k, w) with w = 1/log1p(k·L)
// on the log axis (k > 0), else 1/L.
uniform vec4 uPreintAxes;

// log(1 + x) for x ≥ 0 without the cancellation of log(1.0 + x) at small x (Goldberg,
// "What Every Computer Scientist Should Know About Floating-Point Arithmetic", thm. 4).
float haptLog1p(float x) {
  float y = 1.0 + x;
  return y == 1.0 ? x : log(y) * (x / (y - 1.0));
}

// The length axis u(l) ∈ [0, 1] (PreintegrationTable::lengthToAxis).
float haptPreintLengthAxis(float len) {
  float k = uPreintAxes.z, w = uPreintAxes.w;
#if HAPT_PREINT_AXIS == 0
  return clamp(len * w, 0.0, 1.0);
#elif HAPT_PREINT_AXIS == 1
  return sqrt(clamp(len * w, 0.0, 1.0));
#else
  return k > 0.0 ? clamp(haptLog1p(k * max(len, 0.0)) * w, 0.0, 1.0) : clamp(len * w, 0.0, 1.0);
#endif
}

// Premultiplied (rgb, α) of the segment s_front → s_back over `len` world units.
vec4 haptPreintTable(float sf, float sb, float len) {
  vec3 size = vec3(textureSize(uPreintTable, 0));
  vec3 v = vec3(clamp((vec2(sf, sb) - uPreintAxes.x) * uPreintAxes.y, 0.0, 1.0),
                haptPreintLengthAxis(len));
  // node-centred samples: axis value 0 and 1 fall on the first and last texel centres
  // one level: textureLod spares the derivatives (llvmpipe computes them per quad)
  return textureLod(uPreintTable, (v * (size - 1.0) + 0.5) / size, 0.0);
}
