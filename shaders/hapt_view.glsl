// The view as every HAPT projection stage sees it (geometry stages, the compute pass and
// the vertex stage that draws its cells): the projection, the clip depths, and where a
// ray-space corner lands in clip space.

// Eye to clip space. The projection is part of the variant (HAPT_ORTHOGRAPHIC), so every
// branch on it folds away at compile time.
uniform mat4 uProjection;
#ifdef HAPT_ORTHOGRAPHIC
const bool kPerspective = false;
#else
const bool kPerspective = true;
#endif
uniform float uNear;  // eye-space depth of the near plane
uniform float uFar;

// The clip position of a point on the eye ray through `eye`, at depth D between the near
// and far planes (the exact path's corners: only their screen position matters).
vec4 haptOnRay(vec3 eye) {
  float depth = 0.5 * (uNear + uFar);
  vec3 p = kPerspective ? eye * (depth / -eye.z) : vec3(eye.xy, -depth);
  return uProjection * vec4(p, 1.0);
}
