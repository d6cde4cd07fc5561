#pragma once
// Iso-surfaces drawn inside the volume (`--iso`), the light that shades them (`--light`),
// and the shading both renderers use. GL-free; shaders/iso_shade.glsl mirrors
// shadeIsoSurface() and isoCrossed(). The option text is parsed in
// scene/IsoOptionText.h.
//
// Conventions shared by every renderer, so their images agree:
// - A segment whose scalar goes linearly from s0 to s1 crosses the surface at value v
//   when min(s0, s1) <= v < max(s0, s1) (half-open). A ray through a vertex whose value
//   is exactly v therefore hits the surface once, not twice; a segment with s0 = s1 = v
//   (a cell lying in the surface) does not hit it; a ray that only touches v hits nothing.
// - The hit is at u = (v − s0) / (s1 − s0) along the segment. Several surfaces in one
//   segment are composited in the order the ray meets them, each between the volume in
//   front of it and the volume behind it.
// - The normal is the per-vertex gradient (TetMesh::vertexGradients) interpolated
//   barycentrically at the hit, normalised, and flipped to face the viewer (two-sided).
//   A zero gradient gives the normal facing the viewer.
// - Blinn–Phong, white specular: rgb = colour·(ambient + diffuse·max(n·l, 0))
//   + specular·max(n·h, 0)^shininess, with l toward the light, e toward the eye and
//   h = normalize(l + e). The surface is premultiplied: (rgb·opacity, opacity).
#include <cmath>
#include <cstddef>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace ptvr {

struct IsoSurface {
  double value = 0;
  glm::dvec3 color{1.0};
  double opacity = 1.0;  // in [0, 1]
};

struct Light {
  bool headlight = true;         // at the camera position, moving with it
  glm::dvec3 position{0.0};      // world coordinates, when not a headlight
  double ambient = 0.15, diffuse = 0.75, specular = 0.3, shininess = 40.0;
  // False when there is neither a diffuse nor a specular term: a surface then shows
  // colour·ambient whatever its normal, and no renderer computes or reads gradients
  // (`--light none`; HAPT's HAPT_ISO_UNLIT variant).
  bool needsNormals() const { return diffuse != 0 || specular != 0; }
};

// The palette colour for the i-th surface given without a colour (`--iso 0.5,0.7`, or one
// added in the viewer).
glm::dvec3 isoPaletteColor(std::size_t i);

// True when the segment s0 → s1 crosses `value` (the half-open rule above).
inline bool isoCrossed(double s0, double s1, double value) {
  const double lo = s0 < s1 ? s0 : s1, hi = s0 < s1 ? s1 : s0;
  return lo <= value && value < hi;
}

// Premultiplied colour of a surface point. `gradient` is the interpolated scalar
// gradient, `toEye` and `toLight` point from the surface toward the eye and the light
// (any length, non-zero).
inline glm::dvec4 shadeIsoSurface(const IsoSurface& iso, const Light& light, glm::dvec3 gradient,
                                  glm::dvec3 toEye, glm::dvec3 toLight) {
  const glm::dvec3 e = glm::normalize(toEye);
  const glm::dvec3 l = glm::normalize(toLight);
  const double g = glm::length(gradient);
  glm::dvec3 n = g > 0 ? gradient / g : e;
  if (glm::dot(n, e) < 0) n = -n;
  // A light exactly opposite the eye makes l + e vanish: no highlight then (not NaN).
  const glm::dvec3 lh = l + e;
  const double lhLength = glm::length(lh);
  const double diffuse = glm::max(glm::dot(n, l), 0.0);
  const double nh = lhLength > 0 ? glm::max(glm::dot(n, lh / lhLength), 0.0) : 0.0;
  const double specular = nh > 0 ? std::pow(nh, light.shininess) : 0.0;
  const glm::dvec3 rgb =
      iso.color * (light.ambient + light.diffuse * diffuse) + glm::dvec3(light.specular * specular);
  return {rgb * iso.opacity, iso.opacity};
}

}  // namespace ptvr
