#include "core/ColorConversion.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

namespace ptvr::color {

glm::dvec3 rgbToXyz(glm::dvec3 c) {
  for (int k = 0; k < 3; ++k)
    c[k] = c[k] > 0.04045 ? std::pow((c[k] + 0.055) / 1.055, 2.4) : c[k] / 12.92;
  return {c.r * 0.4124 + c.g * 0.3576 + c.b * 0.1805, c.r * 0.2126 + c.g * 0.7152 + c.b * 0.0722,
          c.r * 0.0193 + c.g * 0.1192 + c.b * 0.9505};
}

glm::dvec3 xyzToRgb(const glm::dvec3& x) {
  glm::dvec3 c{x[0] * 3.2406 + x[1] * -1.5372 + x[2] * -0.4986,
               x[0] * -0.9689 + x[1] * 1.8758 + x[2] * 0.0415,
               x[0] * 0.0557 + x[1] * -0.2040 + x[2] * 1.0570};
  for (int k = 0; k < 3; ++k)
    c[k] = c[k] > 0.0031308 ? 1.055 * std::pow(c[k], 1.0 / 2.4) - 0.055 : 12.92 * c[k];
  const double m = std::max({c.r, c.g, c.b});
  if (m > 1.0) c /= m;
  return glm::max(c, glm::dvec3(0.0));
}

namespace {
constexpr glm::dvec3 kWhite{0.9505, 1.000, 1.089};
}

glm::dvec3 xyzToLab(const glm::dvec3& x) {
  glm::dvec3 v = x / kWhite;
  for (int k = 0; k < 3; ++k)
    v[k] = v[k] > 0.008856 ? std::cbrt(v[k]) : 7.787 * v[k] + 16.0 / 116.0;
  return {116.0 * v.y - 16.0, 500.0 * (v.x - v.y), 200.0 * (v.y - v.z)};
}

glm::dvec3 labToXyz(const glm::dvec3& lab) {
  const double y = (lab.x + 16.0) / 116.0;
  glm::dvec3 v{lab.y / 500.0 + y, y, y - lab.z / 200.0};
  for (int k = 0; k < 3; ++k) {
    const double cube = v[k] * v[k] * v[k];
    v[k] = cube > 0.008856 ? cube : (v[k] - 16.0 / 116.0) / 7.787;
  }
  return v * kWhite;
}

glm::dvec3 rgbToHsv(const glm::dvec3& c) {
  const double mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b});
  const double s = mx > 0 ? (mx - mn) / mx : 0.0;
  double h = 0;
  if (s > 0) {
    const double d = mx - mn;
    if (c.r == mx)
      h = (c.g - c.b) / d / 6.0;
    else if (c.g == mx)
      h = 1.0 / 3.0 + (c.b - c.r) / d / 6.0;
    else
      h = 2.0 / 3.0 + (c.r - c.g) / d / 6.0;
    if (h < 0) h += 1.0;
  }
  return {h, s, mx};
}

glm::dvec3 hsvToRgb(const glm::dvec3& hsv) {
  const double h = hsv.x, s = hsv.y, v = hsv.z;
  constexpr double k6 = 1.0 / 6.0, k3 = 1.0 / 3.0, k23 = 2.0 / 3.0, k56 = 5.0 / 6.0;
  glm::dvec3 c;
  if (h > k6 && h <= k3)
    c = {(k3 - h) / k6, 1, 0};
  else if (h > k3 && h <= 0.5)
    c = {0, 1, (h - k3) / k6};
  else if (h > 0.5 && h <= k23)
    c = {0, (k23 - h) / k6, 1};
  else if (h > k23 && h <= k56)
    c = {(h - k23) / k6, 0, 1};
  else if (h > k56 && h <= 1.0)
    c = {1, 0, (1.0 - h) / k6};
  else
    c = {1, h / k6, 0};
  return (s * c + (1.0 - s)) * v;
}

}  // namespace ptvr::color
