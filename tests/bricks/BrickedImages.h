#pragma once
// What the bricked-image tests share: a transfer function with a narrow peak (a segment
// that a cut moved, or a field a new vertex changed, shows), and the check that the
// bricked image equals the whole one within float noise (issue #18: RMSE ≤ 1e-5), which
// writes the two images and their diff when it fails.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/Image.h"
#include "core/TetMesh.h"
#include "core/TransferFunction.h"
#include "image/ImageCompare.h"
#include "image/ImageIO.h"

namespace ptvr::test {

// Float noise: compositing in another order, and a cut cell's segment integrated as pieces.
inline constexpr double kBrickedMaxRmse = 1e-5;

// A ramp with a narrow opacity peak at 55% of the first array's range; `scale` scales the
// opacities.
inline TransferFunction peakedTf(const TetMesh& m, double scale = 1) {
  const ScalarRange r = m.range(0);
  const double w = r.hi - r.lo, mid = r.lo + 0.55 * w;
  const double unit = 2 * m.bounds().radius() / std::cbrt(double(m.cellCount()));
  return TransferFunction({{r.lo, {0, 0, 1}, 0.05 * scale},
                           {mid - 0.03 * w, {0, 1, 0}, 0.05 * scale},
                           {mid, {1, 1, 0}, 2.0 * scale},
                           {mid + 0.03 * w, {1, 0, 0}, 0.1 * scale},
                           {r.hi, {1, 0, 0}, 0.3 * scale}},
                          unit);
}

// `bricked` equals `whole` within kBrickedMaxRmse, and `whole` covers at least `coverage`
// of its pixels (mean alpha), so that the check compares something.
inline void expectBrickedEqualsWhole(const ImageRGBA& whole, const ImageRGBA& bricked, const std::string& name,
                                     double coverage) {
  const ImageDiff d = compareImages(whole, bricked);
  std::printf("%s: RMSE %.3g, max %.3g\n", name.c_str(), d.rmse, d.maxAbs);
  double alpha = 0;
  for (std::size_t i = 3; i < whole.pixels.size(); i += 4) alpha += whole.pixels[i];
  EXPECT_GT(alpha / double(whole.width * whole.height), coverage) << name << ": the image shows something";
  EXPECT_LE(d.rmse, kBrickedMaxRmse) << name << ": max " << d.maxAbs << " at " << d.worstX << "," << d.worstY;
  if (d.rmse > kBrickedMaxRmse) {
    const std::string base = std::string(PTVR_TEST_OUTPUT) + "/bricks_" + name;
    writeImage(whole, base + "_whole.png");
    writeImage(bricked, base + "_bricked.png");
    writeImage(diffImage(whole, bricked, 100), base + "_diff.png");
  }
}

}  // namespace ptvr::test
