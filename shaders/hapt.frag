#version 450 core
// HAPT fragment stage: integrate the pixel's segment through the cell. The scalar is
// linear along the segment, so the segment is split at every transfer-function
// breakpoint between the front and back scalar; each piece has linear τ and colour and
// is integrated exactly by partial pre-integration (Moreland & Angel 2004), or by the
// average-τ approximation (HAPT_INTEGRATE_LINEAR). Pieces are composited front to back;
// the result is premultiplied for back-to-front `over` blending (ONE, ONE_MINUS_SRC_ALPHA).
// Mirrors ptvr::ppi::integrateSegment (src/integration/SegmentIntegration.cpp).
//
// Iso-surfaces (HAPT_ISO_COUNT > 0): the segment also stops at every iso-value it
// crosses (isoCrossed's half-open rule), in ray order, and the shaded surface
// (iso_shade.glsl, premultiplied) is composited between the volume in front of it and
// the volume behind it. HAPT_NO_VOLUME: the surfaces alone. The hit is at
// u = (v − s_front)/(s_back − s_front) along the segment: on the exact segment (its eye
// space ends) with the gradient interpolated barycentrically there, or, on the HAPT fan,
// at the interpolated depths with the front and back gradients mixed by u. Light: the
// headlight is at the eye (perspective: toLight = toEye = −p; parallel: both the view
// axis, +z); a point light at uIsoLight.xyz (eye space).
#include "bindings.glsl"
#include "hapt_psi.glsl"
#include "hapt_iso.glsl"
#include "hapt_transfer.glsl"
#ifdef HAPT_PREINT_TABLE
#include "hapt_preint_table.glsl"
#endif
#if HAPT_ISO_COUNT > 0
#include "iso_shade.glsl"
#endif

layout(location = 0) out vec4 fragColor;

// The ray through the pixel centre clipped against the tet's four planes (eye space).
// Used by "--interp exact" for every cell and by "--interp hapt" for cells crossing the
// near plane (gExact).
#ifdef HAPT_RECORD_FETCH
// "--projection compute|cpu" with HaptConfig::recordFetch (profiling): the cell's flat
// data is read from its record (hapt_records.glsl, haptLoadCell) instead of arriving as
// varyings: the rasteriser sets up one flat index per triangle instead of 20 to 45
// floats, and each fragment loads 7 to 13 vec4s (slower on llvmpipe: bench/README.md).
#include "hapt_records.glsl"
layout(std430, binding = PTVR_BINDING_SSBO_CELL_RECORDS) readonly buffer Records { vec4 records[]; };
flat in uint gRecord;  // the record's first vec4
vec4 gPlane[4];
vec4 gScalar;
#else
flat in vec4 gPlane[4];
flat in vec4 gScalar;
#endif
// Eye-space xy of the pixel's ray: at depth 1 (perspective: the ray from the eye through
// it) or on the camera plane (orthographic: the ray along −z from it); affine in
// gl_FragCoord, so no matrix inverse per fragment.
uniform vec2 uRayScale;
uniform vec2 uRayOffset;
// The projection is part of the variant (HAPT_ORTHOGRAPHIC), so every branch
// on it folds away at compile time.
#ifdef HAPT_ORTHOGRAPHIC
const bool kPerspective = false;
#else
const bool kPerspective = true;
#endif
uniform float uNear;
uniform float uFar;

#if HAPT_ISO_COUNT > 0
uniform vec4 uIsoMaterial;  // ambient, diffuse, specular, shininess
uniform vec4 uIsoLight;     // eye-space position, w = 1; w = 0: headlight
#endif
#ifdef HAPT_RECORD_FETCH
#if HAPT_ISO_NORMALS
vec3 gGradient[4];
#endif
#if HAPT_ISO_COUNT > 0
vec4 gFaceValue;
uint gConstantFaces;
#endif
// The cell's flat data from its record (hapt_records.glsl's layout).
void haptLoadCell() {
  for (int f = 0; f < 4; ++f) gPlane[f] = records[gRecord + 2u + uint(f)];
  gScalar = records[gRecord + 6u];
#if HAPT_ISO_COUNT > 0
  gFaceValue = records[gRecord + 7u];
  gConstantFaces = floatBitsToUint(records[gRecord + 8u].x);
#endif
#if HAPT_ISO_NORMALS
  for (int f = 0; f < 4; ++f) gGradient[f] = records[gRecord + 9u + uint(f)].xyz;
#endif
}
#else
#if HAPT_ISO_NORMALS
flat in vec3 gGradient[4];
#endif
#if HAPT_ISO_COUNT > 0
flat in vec4 gFaceValue;
flat in uint gConstantFaces;
#endif
void haptLoadCell() {}
#endif
#if HAPT_ISO_COUNT > 0
vec3 exactFront, exactBack;  // the exact segment's ends (eye space)

// The scalar at p, an end of the exact segment on face f (−1: on no face): the face's
// own value where its three vertices share one, so that the two cells on either side of
// a face lying in an iso-surface both see the iso-value itself there and the half-open
// crossing rule gives the hit to exactly one of them (gScalar's plane equation is ± 1
// ulp off, differently in each cell); elsewhere the plane equation (a surface meets a
// non-constant face only along a line, which no pixel ray hits but by chance).
float haptEndScalar(int f, vec3 p) {
  float s = dot(gScalar.xyz, p) + gScalar.w;
  if (f < 0 || (gConstantFaces & (1u << uint(f))) == 0u) return s;
  return f == 0 ? gFaceValue.x : f == 1 ? gFaceValue.y : f == 2 ? gFaceValue.z : gFaceValue.w;
}
#endif

// Of the two cells sharing a face (hapt_geom_common.glsl: planes that are exact
// negatives), the one that owns a ray lying in the face plane: the first non-zero
// component of its normal is positive.
bool haptOwnsPlane(vec3 n) {
  return n.x > 0.0 || (n.x == 0.0 && (n.y > 0.0 || (n.y == 0.0 && n.z > 0.0)));
}

const float HAPT_PARALLEL = 1e-6;

vec3 haptExactSegment() {
  vec2 xy = gl_FragCoord.xy * uRayScale + uRayOffset;
  // t is the eye-space depth along the ray: rays start at the eye (perspective) or on the
  // camera plane (orthographic) and are clipped to [near, far] like the camera's.
  vec3 o = kPerspective ? vec3(0.0) : vec3(xy, 0.0);
  vec3 d = kPerspective ? vec3(xy, -1.0) : vec3(0.0, 0.0, -1.0);
  float t0 = uNear, t1 = uFar;
  float dl = length(d);
#if HAPT_ISO_COUNT > 0
  int faceIn = -1, faceOut = -1;  // the faces the segment enters and leaves by
#endif
  for (int f = 0; f < 4; ++f) {
    float num = dot(gPlane[f].xyz, o) + gPlane[f].w;
    float den = dot(gPlane[f].xyz, d);
    // a ray within 1e-6 rad of the plane counts as parallel to it (the sign of num
    // decides), so that a ray almost along an edge is not cut by its rounded crossings
    den = abs(den) > HAPT_PARALLEL * dl ? den : 0.0;
    float t = -num / den;
#if HAPT_ISO_COUNT > 0
    if (den > 0.0 && t > t0) faceIn = f;
    if (den < 0.0 && t < t1) faceOut = f;
#endif
    if (den > 0.0) t0 = max(t0, t);
    else if (den < 0.0) t1 = min(t1, t);
    // parallel: inside or out, and a ray in the plane belongs to one of its two cells
    else if (num < 0.0 || (num == 0.0 && !haptOwnsPlane(gPlane[f].xyz))) t1 = -1.0;
  }
  if (!(t1 > t0)) return vec3(0.0);
  vec3 a = o + t0 * d, b = o + t1 * d;
#if HAPT_ISO_COUNT > 0
  exactFront = a;
  exactBack = b;
  return vec3(haptEndScalar(faceIn, a), haptEndScalar(faceOut, b), (t1 - t0) * dl);
#else
  return vec3(dot(gScalar.xyz, a) + gScalar.w, dot(gScalar.xyz, b) + gScalar.w,
              (t1 - t0) * dl);
#endif
}

#ifdef HAPT_EXACT
vec3 haptSegment() { return haptExactSegment(); }
#else
flat in uint gExact;
noperspective in vec3 gSegment;
vec3 haptSegment() { return gExact != 0u ? haptExactSegment() : gSegment; }
#endif

#if HAPT_ISO_COUNT > 0 && !HAPT_ISO_NORMALS
// Unlit (HAPT_ISO_UNLIT): colour·ambient, premultiplied; where the ray hits plays no role.
vec4 haptIsoSurface(int i, float u) {
  vec4 c = haptIsoColor(i);
  return vec4(c.rgb * uIsoMaterial.x * c.a, c.a);
}
#elif HAPT_ISO_COUNT > 0
#ifndef HAPT_EXACT
noperspective in vec3 gGradientFront, gGradientBack;
noperspective in vec2 gDepth;
#endif

// Premultiplied colour of surface i hit at u along the segment.
vec4 haptIsoSurface(int i, float u) {
  vec3 p, g;
#ifndef HAPT_EXACT
  if (gExact == 0u) {
    float z = mix(gDepth.x, gDepth.y, u);
    vec2 xy = gl_FragCoord.xy * uRayScale + uRayOffset;
    p = kPerspective ? vec3(xy * -z, z) : vec3(xy, z);
    g = mix(gGradientFront, gGradientBack, u);
  } else
#endif
  {
    p = mix(exactFront, exactBack, u);
    g = vec3(0.0);
    for (int f = 0; f < 4; ++f) g += (dot(gPlane[f].xyz, p) + gPlane[f].w) * gGradient[f];
  }
  vec3 toEye = kPerspective ? -p : vec3(0.0, 0.0, 1.0);
  vec3 toLight = uIsoLight.w != 0.0 ? uIsoLight.xyz - p : toEye;
  vec4 c = haptIsoColor(i);
  return isoShade(c.rgb, c.a, uIsoMaterial, g, toEye, toLight);
}
#endif

vec4 haptPiece(vec4 front, vec4 back, float len) {
#ifdef HAPT_INTEGRATE_LINEAR
  float alpha = 1.0 - exp(-0.5 * (front.a + back.a) * len);
  return vec4(0.5 * (front.rgb + back.rgb) * alpha, alpha);
#else
  return haptLinearSegment(front.rgb, back.rgb, front.a, back.a, len);
#endif
}

void main() {
#ifdef HAPT_CONSTANT_FRAGMENT
  // Profiling only (HaptConfig::constantFragment): what the stages before this one cost.
  fragColor = vec4(1e-7);
  return;
#endif
  haptLoadCell();
  vec3 segment = haptSegment();
  float sf = segment.x, sb = segment.y, len = segment.z;
  if (!(len > 0.0)) discard;
  // One loop over the pieces, no separate one-piece path: llvmpipe runs both sides of
  // every `if` under a lane mask (it only leaves loops early, once all lanes are done),
  // so a one-piece branch beside the loop would cost the loop anyway. Segments without a
  // breakpoint inside (most) leave after the first pass.
  bool ascending = sb > sf;
  float perScalar = sb != sf ? len / abs(sb - sf) : 0.0;
  // the piece that contains the start, seen in the direction of travel
  int k = haptCountBelow(sf, ascending) - 1;
  float s0 = sf;
#ifdef HAPT_PREINT_TABLE
  float a0 = haptPreintScalarAxis(sf);  // s0 on the table's scalar axis
#endif
  vec4 acc = vec4(0.0);
#if HAPT_ISO_COUNT > 0
  // The next surface the ray meets: ascending the first value ≥ sf, descending the last
  // one < sf; it is crossed while it is < sb (ascending) or ≥ sb (descending).
  int j = haptIsoCountBelow(sf) - (ascending ? 0 : 1);
  float perValue = sb != sf ? 1.0 / (sb - sf) : 0.0;
#endif
  for (int guard = 0; guard <= HAPT_NODE_COUNT + HAPT_ISO_COUNT; ++guard) {
#if defined(HAPT_NO_VOLUME) || defined(HAPT_PREINT_WHOLE)
    // no breakpoints to stop at (preint-whole: the table integrates across them)
    float s1 = sb;
#else
    float s1 = ascending ? min(sb, haptNodeX(k + 1)) : max(sb, haptNodeX(k));
#endif
#if HAPT_ISO_COUNT > 0
    float v = haptIsoValue(j);
    bool hit = ascending ? v < sb && v <= s1 : v >= sb && v >= s1;
    if (hit) s1 = v;
#endif
#ifndef HAPT_NO_VOLUME
    float pieceLength = sb != sf ? abs(s1 - s0) * perScalar : len;
#ifdef HAPT_PREINT_TABLE
    // A piece within one breakpoint interval, on the table's adapted scalar axis: its
    // bilinear cell never straddles a kink (PreintegrationTable::integrate).
    float a1 = haptPreintScalarAxis(s1);
    vec4 piece = haptPreintTableAt(a0, a1, pieceLength);
    a0 = a1;
#else
    vec4 piece = haptPiece(haptPieceValue(k, s0), haptPieceValue(k, s1), pieceLength);
#endif
    acc += (1.0 - acc.a) * piece;
#endif
#if HAPT_ISO_COUNT > 0
    if (hit) {
      acc += (1.0 - acc.a) * haptIsoSurface(j, (v - sf) * perValue);
      j += ascending ? 1 : -1;
      s0 = s1;
      continue;
    }
#endif
    if (s1 == sb) break;
    s0 = s1;
    k += ascending ? 1 : -1;
  }
  fragColor = acc;
}
