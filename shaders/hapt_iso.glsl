// The scene's iso-surfaces as the HAPT geometry and fragment stages read them. Their
// number is part of the variant (HAPT_ISO_COUNT, like HAPT_NODE_COUNT); without any
// (HAPT_ISO_COUNT 0, the default) this file declares nothing, so a scene without
// iso-values runs no iso code and binds no gradients (issue #10).
#ifndef HAPT_ISO_COUNT
#define HAPT_ISO_COUNT 0
#endif

// HAPT_ISO_UNLIT: the light has neither a diffuse nor a specular term
// (Light::needsNormals), so a surface shows colour·ambient whatever its normal; no
// gradient is uploaded, fetched, interpolated or passed between the stages.
#if HAPT_ISO_COUNT > 0 && !defined(HAPT_ISO_UNLIT)
#define HAPT_ISO_NORMALS 1
#else
#define HAPT_ISO_NORMALS 0
#endif

#if HAPT_ISO_COUNT > 0
// As in hapt_transfer.glsl: small tables are scanned with unrolled loops whose UBO reads
// are uniform (a per-lane dynamic UBO index is slow on llvmpipe); larger ones are indexed.
#define HAPT_ISO_UNROLLED (HAPT_ISO_COUNT <= 32)

// Sorted by value (ties in the scene's order): value = (v, 0, 0, 0), colour = (r, g, b,
// opacity), not premultiplied.
layout(std140, binding = PTVR_BINDING_UBO_ISO) uniform IsoSurfaces {
  vec4 uIsoValue[HAPT_ISO_COUNT];
  vec4 uIsoColor[HAPT_ISO_COUNT];
};

// Value of surface i, or ±∞ (as ±1e38) beyond the ends.
float haptIsoValue(int i) {
  if (i < 0) return -1e38;
  if (i >= HAPT_ISO_COUNT) return 1e38;
#if HAPT_ISO_UNROLLED
  float v = 0.0;
  for (int j = 0; j < HAPT_ISO_COUNT; ++j)
    if (j == i) v = uIsoValue[j].x;
  return v;
#else
  return uIsoValue[i].x;
#endif
}

vec4 haptIsoColor(int i) {
#if HAPT_ISO_UNROLLED
  vec4 c = vec4(0.0);
  for (int j = 0; j < HAPT_ISO_COUNT; ++j)
    if (j == i) c = uIsoColor[j];
  return c;
#else
  return uIsoColor[i];
#endif
}

// Number of surfaces with value < s.
int haptIsoCountBelow(float s) {
#if HAPT_ISO_UNROLLED
  int count = 0;
  for (int i = 0; i < HAPT_ISO_COUNT; ++i) count += uIsoValue[i].x < s ? 1 : 0;
  return count;
#else
  int lo = 0, hi = HAPT_ISO_COUNT;
  while (lo < hi) {
    int mid = (lo + hi) / 2;
    if (uIsoValue[mid].x < s) lo = mid + 1; else hi = mid;
  }
  return lo;
#endif
}

#endif
