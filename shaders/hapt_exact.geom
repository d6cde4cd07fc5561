#version 450 core
// HAPT geometry stage, "--interp exact" (HAPT_EXACT) with "--projection gs": fetch the
// tetrahedron, project and classify it (Shirley–Tuchman, hapt_classify.glsl) and emit
// only its projected silhouette (1 or 2 triangles, grown outward by a fraction of a
// pixel), with the tet's four eye-space face planes and its scalar as a linear function
// of eye-space position passed flat; the fragment stage clips its own ray against the
// planes, so the segment is exact under perspective and at silhouette edges. The
// silhouette corners are emitted on one depth plane (their screen positions are all that
// matters), so cells that cross the near plane are not clipped away; cells with a vertex
// behind the eye emit the screen rectangle of their near-clipped part instead. The
// projection itself is hapt_cell.glsl's haptExactStrip, which the compute projection
// (hapt_project.comp) runs too.
#ifndef HAPT_EXACT
#error hapt_exact.geom is the HAPT_EXACT variant (ProgramDesc picks hapt_fan.geom otherwise)
#endif
#include "hapt_geom_common.glsl"

void main() {
  vec2 strip[4];
  int corners = haptExactStrip(vTet[0], strip);
  if (corners == 0) return;
  for (int i = 0; i < corners; ++i) emitOnRay(vec3(strip[i], -1.0));
  EndPrimitive();
}
