#pragma once
// Expects the colour `v` (rgb of an evaluated transfer function) to be (r, g, b) within
// `tol`; the failure names the scalar `x` it was evaluated at.
#include <glm/vec4.hpp>
#include <gtest/gtest.h>

namespace ptvr::test {

inline void expectRgb(const glm::dvec4& v, double r, double g, double b, double tol, double x) {
  EXPECT_NEAR(v.r, r, tol) << "x = " << x;
  EXPECT_NEAR(v.g, g, tol) << "x = " << x;
  EXPECT_NEAR(v.b, b, tol) << "x = " << x;
}

}  // namespace ptvr::test
