// The HAPT geometry stages' shared part (Maximo et al. 2010): the interface, fetching a
// tetrahedron into eye space, its face planes and linear scalar (the exact path, which the
// fan also takes for cells crossing the near plane), and the near-clipped rectangle.
// Included by hapt_exact.geom ("--interp exact", HAPT_EXACT) and hapt_fan.geom ("--interp
// hapt"), each with its own main(). The fan's outputs are declared under #ifndef
// HAPT_EXACT, the define hapt.frag reads too.
//
// Exact mode is watertight on knife-edge views (axis-aligned grids; tests/stability):
//  - the cell's vertices are taken in ascending global index and each face plane is
//    built from its three vertices in that order, then negated as a whole to face
//    inwards, so two cells sharing a face get planes that are exact negatives: a ray
//    leaves one exactly where it enters the other (hapt.frag breaks the tie of a ray
//    lying in the plane so that exactly one of the two owns it);
//  - the silhouette is grown outward by a fraction of a pixel (hapt_exact.geom).
//
// Iso-surfaces (HAPT_ISO_COUNT > 0, hapt_iso.glsl): cells whose scalar range holds an
// iso-value are drawn even when transparent, and the vertex gradients (eye space) go to
// the fragment stage. Exact path: flat, each divided by its face plane's value at its
// vertex, so that Σ_f plane_f(p)·gGradient[f] is the barycentric interpolation at p.
// HAPT fan: the gradient and eye depth at the front and back of the thick vertex's
// segment (silhouette corners: the vertex's own), interpolated like the scalars.
// HAPT_NO_VOLUME: only the cells that hold an iso-value are drawn.
#include "bindings.glsl"
#include "hapt_classify.glsl"
#include "hapt_iso.glsl"
#include "hapt_transfer.glsl"

layout(points) in;
layout(triangle_strip, max_vertices = 12) out;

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

// Mesh-local (float offsets from the mesh origin) to eye space; the translation to the
// mesh origin is folded in on the CPU in double, so the GPU never sees large coordinates.
uniform mat4 uModelView;
uniform mat4 uProjection;
// The projection is part of the variant (HAPT_ORTHOGRAPHIC), so every branch
// on it folds away at compile time.
#ifdef HAPT_ORTHOGRAPHIC
const bool kPerspective = false;
#else
const bool kPerspective = true;
#endif
uniform float uNear;  // eye-space depth of the near plane
uniform float uFar;
uniform vec2 uRayScale;  // eye-space ray xy per pixel (hapt.frag)

flat in uint vTet[];

// The exact path's flat outputs (also used by "--interp hapt" for cells that cross the
// near plane, whose fan would be clipped by GL).
flat out vec4 gPlane[4];  // inside: dot(plane.xyz, p) + plane.w ≥ 0 (eye space)
flat out vec4 gScalar;    // s(p) = dot(gScalar.xyz, p) + gScalar.w
#ifndef HAPT_EXACT
flat out uint gExact;             // 1: the fragment clips its own ray (gPlane, gScalar)
// Screen-linear, as HAPT interpolates. Measured against perspective-correct (`smooth`)
// interpolation of the same fan: post.vtk seen from 1.5 radii with a 60° view angle,
// 384², RMSE 9.2e-4 (noperspective) against 2.3e-3 (smooth) to the reference; Oxygen
// Post at the default distance 7.8e-5 against 8.6e-5; the same time. Neither is exact
// under perspective (thickness is not linear in either space); --interp exact is.
noperspective out vec3 gSegment;  // front scalar, back scalar, thickness
#endif
#if HAPT_ISO_NORMALS
flat out vec3 gGradient[4];  // vertex gradient / plane_f(vertex f), eye space (exact path)
#ifndef HAPT_EXACT
noperspective out vec3 gGradientFront, gGradientBack;  // eye space, HAPT fan
noperspective out vec2 gDepth;  // eye-space z of the segment's front and back, HAPT fan
#endif
#endif
vec3 cellGradient[4];  // the vertex gradients in eye space (zero when unlit)
vec3 exactGradient[4];
#if HAPT_ISO_COUNT > 0
flat out vec4 gFaceValue;      // the value of face f where its 3 vertices share it
flat out uint gConstantFaces;  // bit f: face f's 3 vertex values are equal (exact path)
vec4 exactFaceValue;
uint exactConstantFaces;
#endif
// This cell's flat outputs; written before every EmitVertex (outputs are undefined after it).
vec4 cellPlane[4];
vec4 cellScalar;

void writeCellOutputs() {
  for (int f = 0; f < 4; ++f) gPlane[f] = cellPlane[f];
  gScalar = cellScalar;
#if HAPT_ISO_NORMALS
  for (int f = 0; f < 4; ++f) gGradient[f] = exactGradient[f];
#endif
#if HAPT_ISO_COUNT > 0
  gFaceValue = exactFaceValue;
  gConstantFaces = exactConstantFaces;
#endif
}

// A point on the eye ray through `eye`, at depth D between the near and far planes.
void emitOnRay(vec3 eye) {
  float depth = 0.5 * (uNear + uFar);
  vec3 p = kPerspective ? eye * (depth / -eye.z) : vec3(eye.xy, -depth);
  gl_Position = uProjection * vec4(p, 1.0);
  writeCellOutputs();
#ifndef HAPT_EXACT
  gExact = 1u;
  gSegment = vec3(0.0);
#if HAPT_ISO_NORMALS
  gGradientFront = gGradientBack = vec3(0.0);
  gDepth = vec2(0.0);
#endif
#endif
  EmitVertex();
}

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

// Screen rectangle of the part of the cell in front of the near plane: its vertices there
// and the edges' crossings of the plane z = −near (for cells crossing the near plane).
void emitNearClipped(vec3 eye[4]) {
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
  if (!any) return;
  emitOnRay(vec3(lo.x, lo.y, -1.0));
  emitOnRay(vec3(hi.x, lo.y, -1.0));
  emitOnRay(vec3(lo.x, hi.y, -1.0));
  emitOnRay(vec3(hi.x, hi.y, -1.0));
  EndPrimitive();
}

void fetchCell(out vec3 eye[4], out float s[4]) {
  uvec4 t = HAPT_TET(vTet[0]);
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
