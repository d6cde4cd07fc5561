#version 450 core
// VF-Ray's walk in GL compute (issue #16): the GPU backend of `--renderer raycast`
// (--device gpu). One invocation per pixel, 8×8 tiles. Mirrors src/raycast/RayWalk.cpp
// (trace, begin, walk, integrate, crossSurfaces) step for step: the ray and its boundary
// entries (Embree, on the CPU) arrive per pixel; the walk carries the face it entered by,
// gathers one vertex per step, makes three edge tests and picks the exit face from their
// signs; each cell segment is integrated exactly with hapt's GLSL (hapt_transfer.glsl's
// pieces, hapt_psi.glsl's partial pre-integration: the loop of raycast/FloatTransfer.cpp),
// iso-surfaces are shaded with iso_shade.glsl, front to back, with early termination.
//
// Variant: HAPT_NODE_COUNT, HAPT_ISO_COUNT, HAPT_ISO_UNLIT (as hapt's), RAYCAST_NO_VOLUME.
#include "bindings.glsl"
#include "hapt_psi.glsl"
#include "hapt_iso.glsl"
#include "hapt_transfer.glsl"
#include "iso_shade.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

// The walk mesh (raycast/WalkMesh.h): xyz normalised position, w scalar; per cell its
// vertex ids and per face the neighbour word (cell << 2 | its face; 0xffffffff: none).
layout(std430, binding = PTVR_BINDING_SSBO_POSITIONS) readonly buffer Vertices { vec4 vertices[]; };
struct WalkCell {
  uvec4 v, next;
};
layout(std430, binding = PTVR_BINDING_SSBO_TETS) readonly buffer Cells { WalkCell cells[]; };
// The boundary triangles: their vertex ids (entering: every edge test negative) and the
// cell behind with the slot of its vertex opposite the face (cell << 2 | slot).
layout(std430, binding = PTVR_BINDING_SSBO_BOUNDARY) readonly buffer Boundary { uvec4 boundary[]; };
// Per pixel of this chunk: (o, tNear), (d, tFar), (stopAlpha, -, -, -): RayWalk::toWalk.
struct WalkRay {
  vec4 oNear, dFar, extra;
};
layout(std430, binding = PTVR_BINDING_SSBO_RAYS) readonly buffer Rays { WalkRay rays[]; };
// Per pixel its entries' range [first, last) in entryTriangle: the boundary triangles the
// line enters by, sorted by t, with their t (BoundaryEntries::entering).
layout(std430, binding = PTVR_BINDING_SSBO_ENTRIES) readonly buffer Entries { uvec2 entryRange[]; };
// (triangle, t as float bits): an id kept as an integer (as float bits a small id would be
// a denormal, which GLSL lets a driver flush to zero).
layout(std430, binding = PTVR_BINDING_SSBO_ENTRY_LIST) readonly buffer EntryList { uvec2 entryList[]; };
// The premultiplied colour per pixel of this chunk.
layout(std430, binding = PTVR_BINDING_SSBO_IMAGE) writeonly buffer Image { vec4 image[]; };
// WalkCounters, 64-bit as (low, high) pairs: rays, steps, transparent steps, entries,
// re-entries, terminated, fallbacks, step limits, pieces, iso hits.
#define RAYCAST_COUNTERS 10
layout(std430, binding = PTVR_BINDING_SSBO_COUNTERS) buffer Counters { uint counters[2 * RAYCAST_COUNTERS]; };
#if HAPT_ISO_NORMALS
layout(std430, binding = PTVR_BINDING_SSBO_GRADIENTS) readonly buffer Gradients { vec4 gradients[]; };
#endif
// One byte per cell in words: nonzero where the cell can contribute (the cull).
layout(std430, binding = PTVR_BINDING_SSBO_VISIBLE) readonly buffer Visible { uint visible[]; };

uniform uvec2 uChunk;        // the chunk's width and height in pixels
uniform uint uMaxSteps;      // cells + 64 (RayWalk::maxSteps)
uniform float uLengthScale;  // world units per normalised unit (WalkMesh::radius)
#if HAPT_ISO_COUNT > 0
uniform vec4 uIsoMaterial;   // (ambient, diffuse, specular, shininess)
uniform vec4 uIsoLight;      // the point light in local coordinates, w = 0: headlight
uniform vec4 uCentre;        // WalkMesh::centre, local coordinates
#endif

const float kEntryTolerance = 1e-5;  // RayWalk::kEntryTolerance
const uint kNoCell = 0xffffffffu;

// det(d, p, q) = d·(p × q) in a fixed order without contraction, so that swapping p and
// q negates it exactly (RayWalk.h's edgeValue).
float edgeValue(vec3 d, vec3 p, vec3 q) {
  precise float cx = p.y * q.z - p.z * q.y;
  precise float cy = p.z * q.x - p.x * q.z;
  precise float cz = p.x * q.y - p.y * q.x;
  precise float r = d.x * cx + d.y * cy + d.z * cz;
  return r;
}

float depth(vec3 d, vec3 q) {
  precise float t = d.x * q.x + d.y * q.y + d.z * q.z;
  return t;
}

// An exact zero is positive in ascending vertex id.
bool positive(float value, uint a, uint b) { return value > 0.0 || (value == 0.0 && a < b); }

// Front-to-back accumulation (FloatAccumulator): rgb, transmittance.
vec3 accRgb = vec3(0.0);
float accT = 1.0;
uint cPieces = 0u, cIso = 0u;

void add(vec4 premultiplied) {
  accRgb += accT * premultiplied.rgb;
  accT *= 1.0 - premultiplied.a;
}

bool opaque(float stopAlpha) { return accT <= 0.0 || (stopAlpha < 1.0 && 1.0 - accT >= stopAlpha); }

// FloatTransfer::integrate: the segment split at every breakpoint, each piece by partial
// pre-integration.
void integrateTransfer(float len, float sf, float sb) {
#ifndef RAYCAST_NO_VOLUME
  if (!(len > 0.0)) return;
  bool ascending = sb > sf;
  float perScalar = sb != sf ? len / abs(sb - sf) : 0.0;
  int k = haptCountBelow(sf, ascending) - 1;
  float s0 = sf;
  for (int guard = 0; guard <= HAPT_NODE_COUNT; ++guard) {
    float s1 = ascending ? min(sb, haptNodeX(k + 1)) : max(sb, haptNodeX(k));
    float pieceLength = sb != sf ? abs(s1 - s0) * perScalar : len;
    vec4 front = haptPieceValue(k, s0), back = haptPieceValue(k, s1);
    if (front.a > 0.0 || back.a > 0.0) {
      add(haptLinearSegment(front.rgb, back.rgb, front.a, back.a, pieceLength));
      ++cPieces;
    }
    if (s1 == sb) break;
    s0 = s1;
    k += ascending ? 1 : -1;
  }
#endif
}

// The face the ray entered its cell by (RayWalk.h's WalkFace).
uint fIds[3];
vec3 fQ[3];
float fS[3], fT[3], fE[3];

// RayWalk::integrateVolume.
void integrateVolume(float t0, float t1, float s0, float s1, float tNear, float tFar) {
  float ta = max(t0, tNear), tb = min(t1, tFar);
  if (!(tb > ta)) return;
  float len = t1 - t0;
  float sa = ta > t0 ? s0 + (s1 - s0) * ((ta - t0) / len) : s0;
  float sbv = tb < t1 ? s0 + (s1 - s0) * ((tb - t0) / len) : s1;
  integrateTransfer((tb - ta) * uLengthScale, sa, sbv);
}

#if HAPT_ISO_COUNT > 0
// RayWalk::crossSurfaces: the surfaces with min ≤ v < max in the order the ray meets them,
// the volume between them.
void crossSurfaces(float t0, float t1, float s0, float s1, vec3 wOut, uvec3 idOut, vec3 o, vec3 d,
                   float tNear, float tFar, float stopAlpha) {
  float lo = min(s0, s1), hi = max(s0, s1);
  int first = haptIsoCountBelow(lo), last = haptIsoCountBelow(hi);
  int n = min(last - first, 16);
  bool ascending = s1 > s0;
  float invS = 1.0 / (s1 - s0);
  vec3 wIn = vec3(max(0.0, -fE[1]), max(0.0, -fE[2]), max(0.0, -fE[0]));
  float wi = wIn.x + wIn.y + wIn.z;
  wIn = wi > 0.0 ? wIn / wi : vec3(1.0 / 3.0);
  float len = t1 - t0;
  float ta = max(t0, tNear), tb = min(t1, tFar);
  float tPrev = ta;
  float sPrev = len > 0.0 ? s0 + (s1 - s0) * ((ta - t0) / len) : s0;
  for (int h = 0; h < n; ++h) {
    int i = ascending ? first + h : first + n - 1 - h;
    float value = haptIsoValue(i);
    float u = (value - s0) * invS;
    float t = t0 + u * len;
    if (t < tNear) continue;
    if (t > tFar) break;
    if (t > tPrev) integrateTransfer((t - tPrev) * uLengthScale, sPrev, value);
    tPrev = max(tPrev, t);
    sPrev = value;
    vec3 gradient = vec3(0.0);
#if HAPT_ISO_NORMALS
    for (int k = 0; k < 3; ++k)
      gradient += (1.0 - u) * wIn[k] * gradients[fIds[k]].xyz + u * wOut[k] * gradients[idOut[k]].xyz;
#endif
    vec3 toEye = -d;
    vec3 p = uCentre.xyz + uLengthScale * (o + t * d);
    vec3 toLight = uIsoLight.w == 0.0 ? toEye : uIsoLight.xyz - p;
    vec4 c = haptIsoColor(i);
    add(isoShade(c.rgb, c.a, uIsoMaterial, gradient, toEye, toLight));
    ++cIso;
    if (opaque(stopAlpha)) return;
  }
  if (tb > tPrev) integrateTransfer((tb - tPrev) * uLengthScale, sPrev, len > 0.0 ? s0 + (s1 - s0) * ((tb - t0) / len) : s0);
}
#endif

uint cSteps = 0u, cTransparent = 0u, cFallbacks = 0u, cStepLimits = 0u;

// RayWalk::walk from the boundary triangle `tri`: returns the t reached.
float walk(uint tri, float entryT, vec3 o, vec3 d, float tNear, float tFar, float stopAlpha) {
  uvec4 b = boundary[tri];
  for (int k = 0; k < 3; ++k) {
    fIds[k] = b[k];
    vec4 v = vertices[fIds[k]];
    fQ[k] = v.xyz - o;
    fS[k] = v.w;
    fT[k] = depth(d, fQ[k]);
  }
  for (int k = 0; k < 3; ++k) fE[k] = edgeValue(d, fQ[k], fQ[(k + 1) % 3]);
  float w0 = max(0.0, -fE[1]), w1 = max(0.0, -fE[2]), w2 = max(0.0, -fE[0]);
  // precise: the blends round as the C++ (-ffp-contract=off), not fused per call site
  precise float w = w0 + w1 + w2;
  precise float t0 = w > 0.0 ? (w0 * fT[0] + w1 * fT[1] + w2 * fT[2]) / w : entryT;
  precise float s0 = w > 0.0 ? (w0 * fS[0] + w1 * fS[1] + w2 * fS[2]) / w : (fS[0] + fS[1] + fS[2]) / 3.0;
  uint cell = b.w >> 2, fin = b.w & 3u;
  for (uint step = 0u; step < uMaxSteps; ++step) {
    WalkCell record = cells[cell];
    uint V = record.v[fin];
    vec4 pv = vertices[V];
    vec3 qv = pv.xyz - o;
    float tv = depth(d, qv);
    float v[3];
    bool p[3];
    for (int k = 0; k < 3; ++k) {
      v[k] = edgeValue(d, qv, fQ[k]);
      p[k] = !positive(v[k], V, fIds[k]);
    }
    int k = -1;
    for (int j = 0; j < 3; ++j)
      if (p[j] && !p[(j + 1) % 3]) k = j;
    if (k < 0) {
      ++cFallbacks;
      float m[3];
      for (int j = 0; j < 3; ++j) m[j] = min(min(-fE[j], v[(j + 1) % 3]), -v[j]);
      k = 0;
      if (m[1] > m[k]) k = 1;
      if (m[2] > m[k]) k = 2;
    }
    int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    float eOut[3] = float[3](fE[k], -v[k1], v[k]);
    uvec3 idOut = uvec3(fIds[k], fIds[k1], V);
    vec3 wOut = vec3(max(0.0, -eOut[1]), max(0.0, -eOut[2]), max(0.0, -eOut[0]));
    precise float ws = wOut.x + wOut.y + wOut.z;
    precise float t1 = t0, s1 = s0;
    if (ws > 0.0) {
      wOut *= 1.0 / ws;
      t1 = wOut.x * fT[k] + wOut.y * fT[k1] + wOut.z * tv;
      s1 = wOut.x * fS[k] + wOut.y * fS[k1] + wOut.z * pv.w;
    } else {
      wOut = vec3(1.0 / 3.0);
    }
    t1 = max(t1, t0);
    ++cSteps;
    if (((visible[cell >> 2] >> (8u * (cell & 3u))) & 0xffu) != 0u) {
      float ta = max(t0, tNear), tb = min(t1, tFar);
      if (tb >= ta) {
#if HAPT_ISO_COUNT > 0
        int below = haptIsoCountBelow(min(s0, s1));
        if (below < HAPT_ISO_COUNT && haptIsoValue(below) < max(s0, s1))
          crossSurfaces(t0, t1, s0, s1, wOut, idOut, o, d, tNear, tFar, stopAlpha);
        else
#endif
          integrateVolume(t0, t1, s0, s1, tNear, tFar);
      }
    } else {
      ++cTransparent;
    }
    uint opposite = fIds[k2];
    int slot = record.v.x == opposite ? 0 : record.v.y == opposite ? 1 : record.v.z == opposite ? 2 : 3;
    uint nw = record.next[slot];
    if (nw == kNoCell || !(t1 < tFar) || opaque(stopAlpha)) return t1;
    // Carry the exit face (ids[k], ids[k1], V) into the next cell.
    uint ids0 = fIds[k], ids1 = fIds[k1];
    vec3 q0 = fQ[k], q1 = fQ[k1];
    float sv0 = fS[k], sv1 = fS[k1], tt0 = fT[k], tt1 = fT[k1];
    fIds[0] = ids0; fIds[1] = ids1; fIds[2] = V;
    fQ[0] = q0; fQ[1] = q1; fQ[2] = qv;
    fS[0] = sv0; fS[1] = sv1; fS[2] = pv.w;
    fT[0] = tt0; fT[1] = tt1; fT[2] = tv;
    fE[0] = eOut[0]; fE[1] = eOut[1]; fE[2] = eOut[2];
    cell = nw >> 2;
    fin = nw & 3u;
    t0 = t1;
    s0 = s1;
  }
  ++cStepLimits;
  return t0;
}

void count(int i, uint value) {
  if (value == 0u) return;
  uint before = atomicAdd(counters[2 * i], value);
  if (before + value < before) atomicAdd(counters[2 * i + 1], 1u);  // carry
}

void main() {
  uvec2 pixel = gl_GlobalInvocationID.xy;
  if (pixel.x >= uChunk.x || pixel.y >= uChunk.y) return;
  uint index = pixel.y * uChunk.x + pixel.x;
  WalkRay ray = rays[index];
  vec3 o = ray.oNear.xyz, d = ray.dFar.xyz;
  float tNear = ray.oNear.w, tFar = ray.dFar.w, stopAlpha = ray.extra.x;
  uint entries = 0u, reentries = 0u, terminated = 0u;
  if (tFar > tNear) {
    uvec2 range = entryRange[index];
    float reached = -3.4e38;
    bool first = true;
    for (uint e = range.x; e < range.y; ++e) {
      uvec2 entry = entryList[e];
      float entryT = uintBitsToFloat(entry.y);
      if (entryT > tFar) break;
      if (entryT < reached - kEntryTolerance) continue;
      ++entries;
      if (!first) ++reentries;
      first = false;
      reached = max(reached, walk(entry.x, entryT, o, d, tNear, tFar, stopAlpha));
      if (opaque(stopAlpha)) {
        ++terminated;
        break;
      }
      if (!(reached < tFar)) break;
    }
  }
  image[index] = vec4(accRgb, 1.0 - accT);
  count(0, 1u);
  count(1, cSteps);
  count(2, cTransparent);
  count(3, entries);
  count(4, reentries);
  count(5, terminated);
  count(6, cFallbacks);
  count(7, cStepLimits);
  count(8, cPieces);
  count(9, cIso);
}
