// The classic pre-integration table: one trilinear fetch gives the premultiplied colour
// and opacity of a segment from its front scalar, back scalar and length. Mirrors
// ptvr::ppi::PreintegrationTable::lookup (src/integration/PreintegrationTable.{h,cpp}), which
// also documents the axes and builds the table (an RGBA32F 3D texture: x = s_front,
// y = s_back, z = length axis; linear filtering, clamp to edge).
//
// Variant: HAPT_PREINT_AXIS picks the length axis (0 linear, 1 sqrt, 2 log; LengthAxis);
// HAPT_PREINT_WHOLE says the table's scalar axis is ScalarAxis::Uniform (preint-whole).

#include "bindings.glsl"
#ifndef HAPT_PREINT_AXIS
#define HAPT_PREINT_AXIS 2
#endif

layout(binding = PTVR_BINDING_TEX_PREINT) uniform sampler3D uPreintTable;
// PreintegrationTable::shaderAxes(): (smin, 1/(smax − smin), k, w) with w = 1/log1p(k·L)
// on the log axis (k > 0), else 1/L. The scalar range is read by HAPT_PREINT_WHOLE (the
// uniform axis); otherwise the knots below carry the scalar axis.
uniform vec4 uPreintAxes;

// The scalar axis's knots (s, a), increasing (PreintegrationTable::shaderKnots), the last
// repeated into the unused slots; HAPT_PREINT_KNOTS mirrors
// PreintegrationTable::shaderKnotSlots(HAPT_NODE_COUNT).
#ifndef HAPT_NODE_COUNT
#define HAPT_NODE_COUNT 2
#endif
#define HAPT_PREINT_KNOTS ((HAPT_NODE_COUNT < 62 ? HAPT_NODE_COUNT : 62) + 2)
uniform vec2 uPreintKnots[HAPT_PREINT_KNOTS];

// a(s) ∈ [0, 1] (PreintegrationTable::scalarToAxis): linear between the knots around s.
// Every pass reads the same uniform (no per-lane index); an unused slot has no width.
float haptPreintScalarAxis(float s) {
#ifdef HAPT_PREINT_WHOLE
  return clamp((s - uPreintAxes.x) * uPreintAxes.y, 0.0, 1.0);  // ScalarAxis::Uniform
#endif
  s = clamp(s, uPreintKnots[0].x, uPreintKnots[HAPT_PREINT_KNOTS - 1].x);
  float a = 0.0;
  for (int i = 0; i + 1 < HAPT_PREINT_KNOTS; ++i) {
    vec2 k0 = uPreintKnots[i], k1 = uPreintKnots[i + 1];
    if (s >= k0.x && k1.x > k0.x) a = mix(k0.y, k1.y, min((s - k0.x) / (k1.x - k0.x), 1.0));
  }
  return a;
}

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

// Premultiplied (rgb, α) of the segment from scalar-axis value aFront to aBack
// (haptPreintScalarAxis) over `len` world units: callers that walk pieces end to end map
// each scalar once.
vec4 haptPreintTableAt(float aFront, float aBack, float len) {
  vec3 size = vec3(textureSize(uPreintTable, 0));
  vec3 v = vec3(aFront, aBack, haptPreintLengthAxis(len));
  // node-centred samples: axis value 0 and 1 fall on the first and last texel centres
  // one level: textureLod spares the derivatives (llvmpipe computes them per quad)
  return textureLod(uPreintTable, (v * (size - 1.0) + 0.5) / size, 0.0);
}

// Premultiplied (rgb, α) of the segment s_front → s_back over `len` world units.
vec4 haptPreintTable(float sf, float sb, float len) {
  return haptPreintTableAt(haptPreintScalarAxis(sf), haptPreintScalarAxis(sb), len);
}
