#version 450 core
// HAPT geometry stage, "--interp hapt" (Maximo et al. 2010): fetch the tetrahedron,
// project and classify it (Shirley–Tuchman, hapt_classify.glsl) and emit the fan of 1–4
// triangles around the thick vertex; the thick vertex carries (front scalar, back scalar,
// thickness), the silhouette corners (s, s, 0), interpolated linearly in screen space:
// exact under orthographic projection, an approximation under perspective. Cells that
// cross the near plane take the exact path instead (gExact = 1): never dropped. The
// shared part: hapt_geom_common.glsl.
#ifdef HAPT_EXACT
#error hapt_fan.geom is the fan variant (ProgramDesc picks hapt_exact.geom for HAPT_EXACT)
#endif
#include "hapt_geom_common.glsl"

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
  fetchCell(vTet[0], eye, s);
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
