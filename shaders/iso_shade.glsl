// Iso-surface crossing and shading, mirroring ptvr::isoCrossed and ptvr::shadeIsoSurface
// (src/core/IsoSurface.h: read the conventions there). tests/hapt/HaptIsoGLTest.cpp runs
// both on one table of inputs against the C++.

// True when the segment s0 → s1 crosses `value`: min ≤ value < max (half-open, so a ray
// through a vertex at the value hits once, and a cell lying in the surface not at all).
bool isoCrossed(float s0, float s1, float value) {
  float lo = min(s0, s1), hi = max(s0, s1);
  return lo <= value && value < hi;
}

// Premultiplied colour of a surface point: two-sided Blinn–Phong with white specular.
// material = (ambient, diffuse, specular, shininess); gradient, toEye and toLight in one
// frame (any length; toEye and toLight non-zero). A zero gradient faces the viewer.
vec4 isoShade(vec3 color, float opacity, vec4 material, vec3 gradient, vec3 toEye,
              vec3 toLight) {
  vec3 e = normalize(toEye);
  vec3 l = normalize(toLight);
  float g = length(gradient);
  vec3 n = g > 0.0 ? gradient / g : e;
  if (dot(n, e) < 0.0) n = -n;
  // A light exactly opposite the eye makes l + e vanish: no highlight then (not NaN).
  vec3 lh = l + e;
  float lhLength = length(lh);
  float diffuse = max(dot(n, l), 0.0);
  float nh = lhLength > 0.0 ? max(dot(n, lh / lhLength), 0.0) : 0.0;
  // pow(0, y) is undefined in GLSL: guard it as the C++ does
  float specular = nh > 0.0 ? pow(nh, material.w) : 0.0;
  vec3 rgb = color * (material.x + material.y * diffuse) + vec3(material.z * specular);
  return vec4(rgb * opacity, opacity);
}
