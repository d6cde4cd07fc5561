#version 450 core
// HAPT geometry stage (Maximo et al. 2010): fetch the tetrahedron, project and classify
// it (Shirley–Tuchman, hapt_classify.glsl) and emit triangles.
//
// Default ("--interp hapt"): the fan of 1–4 triangles around the thick vertex; the thick
// vertex carries (front scalar, back scalar, thickness), the silhouette corners (s, s, 0),
// interpolated linearly in screen space: exact under orthographic projection, an
// approximation under perspective.
//
// HAPT_EXACT ("--interp exact"): only the projected silhouette (1 or 2 triangles), with
// the tet's four eye-space face planes and its scalar as a linear function of eye-space
// position passed flat; the fragment stage clips its own ray against the planes, so the
// segment is exact under perspective and at silhouette edges. The silhouette corners are
// emitted on one depth plane (their screen positions are all that matters), so cells
// that cross the near plane are not clipped away; cells with a vertex behind the eye
// emit the screen rectangle of their near-clipped part instead. In hapt mode, cells that
// cross the near plane take that same exact path (gExact = 1): never dropped.
// Exact mode is watertight on knife-edge views (axis-aligned grids; tests/stability):
//  - the cell's vertices are taken in ascending global index and each face plane is
//    built from its three vertices in that order, then negated as a whole to face
//    inwards, so two cells sharing a face get planes that are exact negatives: a ray
//    leaves one exactly where it enters the other (hapt.frag breaks the tie of a ray
//    lying in the plane so that exactly one of the two owns it);
//  - the silhouette is grown outward by HAPT_SILHOUETTE_GROW pixels, so a pixel centre on
//    an edge shared by two silhouettes (a T-junction, or an edge-on face whose ray the
//    rasteriser gives to the cell that does not own it) reaches both cells; the
//    fragment's ray clip decides coverage exactly, so the margin costs only a few
//    discarded fragments along the silhouettes.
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

// Outward margin of the exact mode's silhouettes, in pixels: well above the rasteriser's
// vertex snapping (1/256 px on llvmpipe) and the ray's rounding, small enough that the
// extra fragments are few.
const float HAPT_SILHOUETTE_GROW = 1.0 / 32.0;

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

// Emits the convex silhouette q[0..3] (ray space: eye xy / depth, or eye xy when
// parallel; a triangle when !quad, q[3] = q[2]) grown outward by HAPT_SILHOUETTE_GROW
// pixels.
void emitGrownSilhouette(vec2 q[4], bool quad) {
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
  emitOnRay(vec3(q[0], -1.0));
  emitOnRay(vec3(q[1], -1.0));
  if (quad) {  // convex quad q0 q1 q2 q3 as the strip q0 q1 q3 q2
    q[3] += grow * pixel * haptMiter(n23, n30);
    emitOnRay(vec3(q[3], -1.0));
  }
  emitOnRay(vec3(q[2], -1.0));
  EndPrimitive();
}

#ifdef HAPT_EXACT
void main() {
  vec3 eye[4];
  float s[4];
  fetchCell(eye, s);
  bool behind = false;
  for (int k = 0; k < 4; ++k) behind = behind || (kPerspective && -eye[k].z < 0.5 * uNear);
  if (!setExactCell(eye, s)) return;
  if (behind) {
    emitNearClipped(eye);
    return;
  }
  HaptProjection r = haptClassify(eye, s, kPerspective);
  if (r.kind == 0) return;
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
  emitGrownSilhouette(q, corners == 4);
}

#else
#if HAPT_ISO_NORMALS
// The vertex gradients' linear interpolant at p (a point in or on the cell); the cell's
// mean gradient when the cell is flat.
vec3 gradientAt(vec3 eye[4], vec3 p) {
  mat3 e = mat3(eye[1] - eye[0], eye[2] - eye[0], eye[3] - eye[0]);
  float det = determinant(e);
  float scale = max(max(length(e[0]), length(e[1])), length(e[2]));
  if (!(abs(det) > 1e-7 * scale * scale * scale))
    return 0.25 * (cellGradient[0] + cellGradient[1] + cellGradient[2] + cellGradient[3]);
  vec3 w = inverse(e) * (p - eye[0]);
  return (1.0 - w.x - w.y - w.z) * cellGradient[0] + w.x * cellGradient[1] +
         w.y * cellGradient[2] + w.z * cellGradient[3];
}

// The iso outputs of the next vertex: gradient and eye z at the front and back.
void setIsoVertex(vec3 front, vec3 back, float frontZ, float backZ) {
  gGradientFront = front;
  gGradientBack = back;
  gDepth = vec2(frontZ, backZ);
}
#endif

void emitVertex(vec3 eye, vec3 segment) {
  gl_Position = uProjection * vec4(eye, 1.0);
  writeCellOutputs();
  gExact = 0u;
  gSegment = segment;
  EmitVertex();
}

void main() {
  vec3 eye[4];
  float s[4];
  fetchCell(eye, s);
  for (int f = 0; f < 4; ++f) cellPlane[f] = vec4(0.0);
  cellScalar = vec4(0.0);
  bool crossesNear = false;
  for (int k = 0; k < 4; ++k) crossesNear = crossesNear || -eye[k].z < uNear;
  if (crossesNear) {
    // GL would clip the fan at the near plane and lose the part of the cell in front of
    // it: these few cells take the exact path instead (the fragment clips its own ray).
    if (setExactCell(eye, s)) emitNearClipped(eye);
    return;
  }
  HaptProjection r = haptClassify(eye, s, kPerspective);
  vec3 thick = vec3(r.frontScalar, r.backScalar, r.thickness);
#if HAPT_ISO_NORMALS
  vec3 frontGradient = gradientAt(eye, r.front), backGradient = gradientAt(eye, r.back);
#endif
  for (int i = 0; i < r.kind; ++i) {
    int a = r.tri[i].x, b = r.tri[i].y;
#if HAPT_ISO_NORMALS
    setIsoVertex(frontGradient, backGradient, r.front.z, r.back.z);
#endif
    emitVertex(r.front, thick);
#if HAPT_ISO_NORMALS
    setIsoVertex(cellGradient[a], cellGradient[a], eye[a].z, eye[a].z);
#endif
    emitVertex(eye[a], vec3(s[a], s[a], 0.0));
#if HAPT_ISO_NORMALS
    setIsoVertex(cellGradient[b], cellGradient[b], eye[b].z, eye[b].z);
#endif
    emitVertex(eye[b], vec3(s[b], s[b], 0.0));
    EndPrimitive();
  }
}
#endif
