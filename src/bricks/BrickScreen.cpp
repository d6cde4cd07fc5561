#include "bricks/BrickScreen.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace ptvr::bricks {

PixelRect screenRect(const glm::dvec3& lo, const glm::dvec3& hi, const Camera& camera, int width, int height) {
  const PixelRect whole = PixelRect::whole(width, height);
  const glm::dmat4 toClip = camera.projectionMatrix(double(width) / double(height)) * camera.viewMatrix();
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec4 p(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z, 1.0);
    const glm::dvec4 c = toClip * p;
    // A corner at or behind the eye plane: the projection of the box is unbounded.
    if (!(c.w > 1e-12 * (std::abs(c.x) + std::abs(c.y) + std::abs(c.z) + 1.0))) return whole;
    const double px = (c.x / c.w + 1.0) * 0.5 * double(width);
    const double py = (1.0 - c.y / c.w) * 0.5 * double(height);  // row 0 at the top
    x0 = std::min(x0, px), x1 = std::max(x1, px);
    y0 = std::min(y0, py), y1 = std::max(y1, py);
  }
  auto toPixel = [](double v, int limit) {
    return int(std::clamp(v, -1.0, double(limit) + 1.0));
  };
  return PixelRect{toPixel(std::floor(x0) - 1, width), toPixel(std::floor(y0) - 1, height),
                   toPixel(std::ceil(x1) + 1, width), toPixel(std::ceil(y1) + 1, height)}
      .clampedTo(width, height);
}

}  // namespace ptvr::bricks
