#pragma once
// Where a brick can show on screen: the pixels its k-d box covers for a camera, so that
// compositing (and the test of whether the brick is hidden) touches only those. GL-free.
#include "bricks/BrickPartition.h"
#include "core/Camera.h"
#include "core/Image.h"

namespace ptvr::bricks {

// The pixels the box [lo, hi] (world coordinates) can cover in a width × height image
// (row 0 at the top), widened by a pixel each side; the whole image when a corner lies at
// or behind the eye plane (a perspective box around or beside the eye). A box wholly
// outside the view gives an empty rect.
PixelRect screenRect(const glm::dvec3& lo, const glm::dvec3& hi, const Camera& camera, int width, int height);

inline PixelRect screenRect(const Brick& brick, const Camera& camera, int width, int height) {
  return screenRect(brick.lo, brick.hi, camera, width, height);
}

}  // namespace ptvr::bricks
