// scene::cameraArgs, the camera as `ptvr render` options, read back exactly: every field,
// the view and the projection matrix, also right after elevation() (where the view-up
// written is the one the view matrix uses). Through the CLI's own parser: ViewArgsTest.
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/Camera.h"
#include "scene/ViewArgs.h"

using namespace ptvr;
using scene::cameraArgs;

namespace {

Bounds box(glm::dvec3 lo, glm::dvec3 hi) {
  Bounds b;
  b.extend(lo);
  b.extend(hi);
  return b;
}

// Parses the cameraArgs() line back (test-local parser) the way makeScene reads it:
// the view-up orthogonalized (scene/ViewOptions.cpp), which is what cameraArgs writes for.
Camera parseOptions(const std::string& line) {
  std::istringstream in(line);
  std::map<std::string, std::string> opt;
  std::string key;
  Camera c;
  while (in >> key) {
    if (key == "--parallel") {
      c.parallel = true;
      continue;
    }
    std::string value;
    in >> value;
    opt[key] = value;
  }
  auto nums = [](const std::string& s) {
    std::vector<double> v;
    std::size_t pos = 0;
    while (pos <= s.size()) {
      const std::size_t comma = s.find(',', pos);
      v.push_back(std::strtod(s.substr(pos, comma - pos).c_str(), nullptr));
      if (comma == std::string::npos) break;
      pos = comma + 1;
    }
    return v;
  };
  auto vec = [&](const std::string& k) {
    const auto v = nums(opt.at(k));
    EXPECT_EQ(v.size(), 3u) << k;
    return glm::dvec3(v[0], v[1], v[2]);
  };
  c.position = vec("--camera-position");
  c.focalPoint = vec("--focal-point");
  c.viewUp = vec("--view-up");
  c.viewAngle = nums(opt.at("--view-angle")).at(0);
  if (opt.count("--parallel-scale")) c.parallelScale = nums(opt.at("--parallel-scale")).at(0);
  const auto clip = nums(opt.at("--clipping-range"));
  EXPECT_EQ(clip.size(), 2u);
  c.nearClip = clip.at(0);
  c.farClip = clip.at(1);
  c.orthogonalizeViewUp();
  return c;
}

}  // namespace

TEST(CameraArgsTest, RoundTrips) {
  Camera c = Camera::reset(box({-1.1, 2.3, 0.7}, {3.3, 2.55, 7.1}));
  c.azimuth(33.3);
  c.elevation(12.1);
  c.orthogonalizeViewUp();
  c.zoom(1.7);
  for (bool parallel : {false, true}) {
    c.parallel = parallel;
    const std::string line = cameraArgs(c);
    EXPECT_EQ(line.find("--parallel") != std::string::npos, parallel) << line;
    const Camera d = parseOptions(line);
    EXPECT_EQ(d.position, c.position) << line;
    EXPECT_EQ(d.focalPoint, c.focalPoint);
    EXPECT_EQ(d.viewUp, c.viewUp);
    EXPECT_EQ(d.viewAngle, c.viewAngle);
    EXPECT_EQ(d.parallel, c.parallel);
    if (parallel) {
      EXPECT_EQ(d.parallelScale, c.parallelScale);
    }
    EXPECT_EQ(d.nearClip, c.nearClip);
    EXPECT_EQ(d.farClip, c.farClip);
    EXPECT_EQ(d.viewMatrix(), c.viewMatrix());
    EXPECT_EQ(d.projectionMatrix(1.25), c.projectionMatrix(1.25));
  }
  // Right after elevation the line carries the transform's view-up, so the parsed camera
  // renders the same image.
  c.elevation(90);
  const Camera e = parseOptions(cameraArgs(c));
  EXPECT_EQ(e.viewMatrix(), c.viewMatrix());
}
