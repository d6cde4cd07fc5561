// One tetrahedron's projection for the exact path, shared by every projection stage:
// the geometry stages (hapt_geom_common.glsl, "--projection gs") and the compute pass
// that writes the same cells into a buffer ("--projection compute", hapt_project.comp).
// Both run this code, so what reaches the fragment stage is the same arithmetic.
//   fetchCell:       the cell's vertices in eye space and its scalars
//   setExactCell:    its face planes and linear scalar (the exact path's flat data)
//   haptExactStrip:  the silhouette grown by HAPT_SILHOUETTE_GROW pixels, or the screen
//                    rectangle of a cell crossing the near plane, as a triangle strip of
//                    0, 3 or 4 corners in ray space (eye xy / depth; parallel: eye xy)
//   haptOnRay:       a ray-space corner's clip position
// The CPU projection (hapt/CpuProjection.cpp) mirrors setExactCell and haptExactStrip.
//
// Exact mode is watertight on knife-edge views (axis-aligned grids; tests/stability):
//  - the cell's vertices are taken in ascending global index and each face plane is
//    built from its three vertices in that order, then negated as a whole to face
//    inwards, so two cells sharing a face get planes that are exact negatives: a ray
//    leaves one exactly where it enters the other (hapt.frag breaks the tie of a ray
//    lying in the plane so that exactly one of the two owns it);
//  - the silhouette is grown outward by a fraction of a pixel (haptGrownStrip).
//
// Iso-surfaces (HAPT_ISO_COUNT > 0, hapt_iso.glsl): the vertex gradients (eye space),
// each divided by its face plane's value at its vertex, so that Σ_f plane_f(p)·gradient_f
// is the barycentric interpolation at p; and the value of each face whose three vertices
// share one.
#include "bindings.glsl"
#include "hapt_classify.glsl"
#include "hapt_iso.glsl"

#ifdef HAPT_TEXTURE_BUFFERS
// Profiling variant (HaptConfig::textureBuffers): the same buffers read through texture
// buffers, to compare the two fetch paths.
layout(binding = PTVR_BINDING_TEX_POSITIONS) uniform samplerBuffer uPositionTexels;
layout(binding = PTVR_BINDING_TEX_SCALARS) uniform samplerBuffer uScalarTexels;
layout(binding = PTVR_BINDING_TEX_TETS) uniform usamplerBuffer uTetTexels;
#define HAPT_TET(i) texelFetch(uTetTexels, int(i))
#define HAPT_POSITION(i) texelFetch(uPositionTexels, int(i)).xyz
#define HAPT_SCALAR(i) texelFetch(uScalarTexels, int(i)).x
#else
layout(std430, binding = PTVR_BINDING_SSBO_POSITIONS) readonly buffer Positions { vec4 positions[]; };
layout(std430, binding = PTVR_BINDING_SSBO_SCALARS) readonly buffer Scalars { float scalars[]; };
layout(std430, binding = PTVR_BINDING_SSBO_TETS) readonly buffer Tets { uvec4 tets[]; };
#define HAPT_TET(i) tets[i]
#define HAPT_POSITION(i) positions[i].xyz
#define HAPT_SCALAR(i) scalars[i]
#endif
#if HAPT_ISO_NORMALS
layout(std430, binding = PTVR_BINDING_SSBO_GRADIENTS) readonly buffer Gradients { vec4 gradients[]; };
#endif

#include "hapt_view.glsl"
uniform mat4 uModelView;  // mesh-local offsets to eye space (hapt_view.glsl)
uniform vec2 uRayScale;   // eye-space ray xy per pixel (hapt.frag)

vec3 cellGradient[4];  // the vertex gradients in eye space (zero when unlit)
vec3 exactGradient[4];
#if HAPT_ISO_COUNT > 0
vec4 exactFaceValue;
uint exactConstantFaces;
#endif
// This cell's flat data (the exact path's face planes and linear scalar).
vec4 cellPlane[4];
vec4 cellScalar;

// The vertices of face f (opposite vertex f), in ascending order.
const ivec3 HAPT_FACE[4] = ivec3[4](ivec3(1, 2, 3), ivec3(0, 2, 3), ivec3(0, 1, 3), ivec3(0, 1, 2));

// Face planes, oriented towards the opposite vertex, and the scalar as a linear function
// of eye-space position; false for a flat cell (no volume to integrate). Each plane comes
// from its vertices in ascending order and is negated as a whole: in exact mode the
// vertices are in ascending global index (fetchCell), so the neighbour across the face
// gets the exact negative.
bool setExactCell(vec3 eye[4], float s[4]) {
  for (int f = 0; f < 4; ++f) {
    vec3 a = eye[HAPT_FACE[f].x], b = eye[HAPT_FACE[f].y], c = eye[HAPT_FACE[f].z];
    vec3 n = cross(b - a, c - a);
    vec4 plane = vec4(n, -dot(n, a)) * inversesqrt(dot(n, n));  // unit normal
    cellPlane[f] = dot(plane.xyz, eye[f]) + plane.w < 0.0 ? -plane : plane;
  }
  // Scalar gradient: solve (x_k − x_0)·g = s_k − s_0.
  mat3 e = mat3(eye[1] - eye[0], eye[2] - eye[0], eye[3] - eye[0]);
  float det = determinant(e);
  float scale = max(max(length(e[0]), length(e[1])), length(e[2]));
  if (!(abs(det) > 1e-7 * scale * scale * scale)) return false;
  vec3 g = inverse(transpose(e)) * vec3(s[1] - s[0], s[2] - s[0], s[3] - s[0]);
  cellScalar = vec4(g, s[0] - dot(g, eye[0]));
#if HAPT_ISO_NORMALS
  // plane_f(p) / plane_f(vertex f) is p's barycentric weight of vertex f (> 0: not flat)
  for (int f = 0; f < 4; ++f)
    exactGradient[f] = cellGradient[f] / (dot(cellPlane[f].xyz, eye[f]) + cellPlane[f].w);
#endif
#if HAPT_ISO_COUNT > 0
  // A face whose three vertices have one value carries it exactly (hapt.frag: the plane
  // equation would give it ± 1 ulp, differently in the two cells sharing the face).
  exactConstantFaces = 0u;
  for (int f = 0; f < 4; ++f) {
    ivec3 v = HAPT_FACE[f];
    exactFaceValue[f] = s[v.x];
    if (s[v.x] == s[v.y] && s[v.y] == s[v.z]) exactConstantFaces |= 1u << f;
  }
#endif
  return true;
}

// Screen rectangle of the part of the cell in front of the near plane (its vertices there
// and the edges' crossings of the plane z = −near), as the strip lo-lo, hi-lo, lo-hi,
// hi-hi; false when no part is in front.
bool haptNearClipped(vec3 eye[4], out vec2 strip[4]) {
  vec2 lo = vec2(1e30), hi = vec2(-1e30);
  bool any = false;
  for (int i = 0; i < 4; ++i) {
    if (-eye[i].z >= uNear) {
      vec2 q = kPerspective ? eye[i].xy / -eye[i].z : eye[i].xy;
      lo = min(lo, q); hi = max(hi, q); any = true;
    }
    for (int j = i + 1; j < 4; ++j) {
      float di = -eye[i].z - uNear, dj = -eye[j].z - uNear;
      if ((di < 0.0) != (dj < 0.0)) {
        vec3 x = mix(eye[i], eye[j], di / (di - dj));
        vec2 q = kPerspective ? x.xy / uNear : x.xy;
        lo = min(lo, q); hi = max(hi, q); any = true;
      }
    }
  }
  strip[0] = lo;
  strip[1] = vec2(hi.x, lo.y);
  strip[2] = vec2(lo.x, hi.y);
  strip[3] = hi;
  return any;
}

void fetchCell(uint tet, out vec3 eye[4], out float s[4]) {
  uvec4 t = HAPT_TET(tet);
#ifdef HAPT_EXACT
  // ascending global index (setExactCell): a sorting network of five compare-exchanges
  uvec2 p = uvec2(min(t.x, t.y), max(t.x, t.y)), q = uvec2(min(t.z, t.w), max(t.z, t.w));
  t = uvec4(min(p.x, q.x), max(p.x, q.x), min(p.y, q.y), max(p.y, q.y));  // t.x, t.w final
  t.yz = uvec2(min(t.y, t.z), max(t.y, t.z));
#endif
  for (int k = 0; k < 4; ++k) {
    eye[k] = (uModelView * vec4(HAPT_POSITION(t[k]), 1.0)).xyz;
    s[k] = HAPT_SCALAR(t[k]);
  }
#if HAPT_ISO_NORMALS
  // The view is rigid, so a gradient turns with the rotation part only.
  for (int k = 0; k < 4; ++k) {
    cellGradient[k] = mat3(uModelView) * gradients[t[k]].xyz;
    exactGradient[k] = vec3(0.0);
  }
#endif
#if HAPT_ISO_COUNT > 0
  exactFaceValue = vec4(0.0);
  exactConstantFaces = 0u;
#endif
}

#ifdef HAPT_EXACT
// Outward margin of the exact mode's silhouettes, in pixels: well above the rasteriser's
// vertex snapping (1/256 px on llvmpipe) and the ray's rounding, small enough that the
// extra fragments are few. A pixel centre on an edge shared by two silhouettes (a
// T-junction, or an edge-on face whose ray the rasteriser gives to the cell that does not
// own it) then reaches both cells; the fragment's ray clip decides coverage exactly, so
// the margin costs only a few discarded fragments along the silhouettes.
const float HAPT_SILHOUETTE_GROW = 1.0 / 32.0;

// Outward normal of the silhouette edge a → b (pixel space; `side` the polygon's
// orientation), 0 for an edge of no length.
vec2 haptEdgeNormal(vec2 a, vec2 b, float side) {
  vec2 e = b - a;
  float l = length(e);
  return l > 0.0 ? (side / l) * vec2(e.y, -e.x) : vec2(0.0);
}

// Moves a corner so that both its edges (outward normals m, n) move out by 1: the miter
// (m + n)/(1 + m·n), its length capped near 3 at sharp corners. An edge of no length
// (normal 0) leaves the corner on the other edge's normal.
vec2 haptMiter(vec2 m, vec2 n) { return (m + n) / max(1.0 + dot(m, n), 0.25); }

// The convex silhouette q[0..3] (ray space; a triangle when !quad, q[3] = q[2]) grown
// outward by HAPT_SILHOUETTE_GROW pixels, as a strip: q0 q1 q3 q2 (quad) or q0 q1 q2.
int haptGrownStrip(vec2 q[4], bool quad, out vec2 strip[4]) {
  vec2 pixel = abs(uRayScale);
  vec2 p[4];
  for (int i = 0; i < 4; ++i) p[i] = q[i] / pixel;
  float area = (p[0].x - p[2].x) * (p[1].y - p[3].y) - (p[1].x - p[3].x) * (p[0].y - p[2].y);
  if (!quad) area = haptOrient(p[0], p[1], p[2]);
  float side = area < 0.0 ? -1.0 : 1.0;
  vec2 n01 = haptEdgeNormal(p[0], p[1], side), n12 = haptEdgeNormal(p[1], p[2], side);
  vec2 n23 = haptEdgeNormal(p[2], p[3], side), n30 = haptEdgeNormal(p[3], p[0], side);
  if (!quad) n23 = n30 = haptEdgeNormal(p[2], p[0], side);
  float grow = HAPT_SILHOUETTE_GROW;
  q[0] += grow * pixel * haptMiter(n30, n01);
  q[1] += grow * pixel * haptMiter(n01, n12);
  q[2] += grow * pixel * haptMiter(n12, n23);
  strip[0] = q[0];
  strip[1] = q[1];
  if (quad) {
    q[3] += grow * pixel * haptMiter(n23, n30);
    strip[2] = q[3];
    strip[3] = q[2];
    return 4;
  }
  strip[2] = q[2];
  strip[3] = q[2];
  return 3;
}

// The exact path's projection of cell `tet`: sets its flat data (setExactCell) and
// returns the strip to draw (0, 3 or 4 corners in ray space): the grown silhouette, or
// the near-clipped rectangle of a cell with a vertex closer than half the near distance.
int haptExactStrip(uint tet, out vec2 strip[4]) {
  for (int i = 0; i < 4; ++i) strip[i] = vec2(0.0);
  vec3 eye[4];
  float s[4];
  fetchCell(tet, eye, s);
  bool behind = false;
  for (int k = 0; k < 4; ++k) behind = behind || (kPerspective && -eye[k].z < 0.5 * uNear);
  if (!setExactCell(eye, s)) return 0;
  if (behind) return haptNearClipped(eye, strip) ? 4 : 0;
  HaptProjection r = haptClassify(eye, s, kPerspective);
  if (r.kind == 0) return 0;
  // The silhouette: the fan's outer corners in order (3 or 4 of them), in ray space.
  int corners = r.kind == 4 ? 4 : 3;
  int c[4] = int[4](0, 0, 0, 0);
  if (r.kind == 1) {  // X coincides with the corner it replaces
    c[0] = r.tri[0].x; c[1] = r.tri[0].y;
  } else {
    for (int i = 0; i < corners; ++i) c[i] = r.tri[i].x;
  }
  if (r.kind == 2) c[2] = r.tri[1].y;  // corners minus[1], zero, minus[0]
  vec2 q[4];
  if (r.kind == 1) {
    q[0] = r.thick; q[1] = r.p[c[0]]; q[2] = r.p[c[1]];
  } else {
    for (int i = 0; i < 3; ++i) q[i] = r.p[c[i]];
  }
  q[3] = corners == 4 ? r.p[c[3]] : q[2];
  return haptGrownStrip(q, corners == 4, strip);
}
#endif
