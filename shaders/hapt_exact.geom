#version 450 core
// HAPT geometry stage, "--interp exact" (HAPT_EXACT): fetch the tetrahedron, project and
// classify it (Shirley–Tuchman, hapt_classify.glsl) and emit only its projected
// silhouette (1 or 2 triangles), with the tet's four eye-space face planes and its scalar
// as a linear function of eye-space position passed flat; the fragment stage clips its
// own ray against the planes, so the segment is exact under perspective and at silhouette
// edges. The silhouette corners are emitted on one depth plane (their screen positions
// are all that matters), so cells that cross the near plane are not clipped away; cells
// with a vertex behind the eye emit the screen rectangle of their near-clipped part
// instead. The silhouette is grown outward by HAPT_SILHOUETTE_GROW pixels, so a pixel
// centre on an edge shared by two silhouettes (a T-junction, or an edge-on face whose ray
// the rasteriser gives to the cell that does not own it) reaches both cells; the
// fragment's ray clip decides coverage exactly, so the margin costs only a few discarded
// fragments along the silhouettes. The shared part: hapt_geom_common.glsl.
#ifndef HAPT_EXACT
#error hapt_exact.geom is the HAPT_EXACT variant (ProgramDesc picks hapt_fan.geom otherwise)
#endif
#include "hapt_geom_common.glsl"

// Outward margin of the exact mode's silhouettes, in pixels: well above the rasteriser's
// vertex snapping (1/256 px on llvmpipe) and the ray's rounding, small enough that the
// extra fragments are few.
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
