// The HAPT geometry stages' shared part (Maximo et al. 2010): the interface and the
// emitting of what hapt_cell.glsl computes (the cell's vertices in eye space, its face
// planes and linear scalar, the exact path's strip). Included by hapt_exact.geom
// ("--interp exact", HAPT_EXACT) and hapt_fan.geom ("--interp hapt"), each with its own
// main(). The fan's outputs are declared under #ifndef HAPT_EXACT, the define hapt.frag
// reads too.
//
// Iso-surfaces (HAPT_ISO_COUNT > 0): cells whose scalar range holds an iso-value are drawn
// even when transparent, and the vertex gradients (eye space) go to the fragment stage.
// Exact path: flat, as hapt_cell.glsl prepares them. HAPT fan: the gradient and eye depth
// at the front and back of the thick vertex's segment (silhouette corners: the vertex's
// own), interpolated like the scalars. HAPT_NO_VOLUME: only the cells that hold an
// iso-value are drawn.
#include "hapt_cell.glsl"
#include "hapt_transfer.glsl"

layout(points) in;
layout(triangle_strip, max_vertices = 12) out;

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
#if HAPT_ISO_COUNT > 0
flat out vec4 gFaceValue;      // the value of face f where its 3 vertices share it
flat out uint gConstantFaces;  // bit f: face f's 3 vertex values are equal (exact path)
#endif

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
  gl_Position = haptOnRay(eye);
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

// The screen rectangle of the part of the cell in front of the near plane (for cells
// crossing the near plane).
void emitNearClipped(vec3 eye[4]) {
  vec2 strip[4];
  if (!haptNearClipped(eye, strip)) return;
  for (int i = 0; i < 4; ++i) emitOnRay(vec3(strip[i], -1.0));
  EndPrimitive();
}
