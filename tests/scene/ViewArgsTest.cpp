// The view printed as `ptvr render` options reads back to the same view: command-line
// arguments -> CLI11 (cli::addViewOptions) -> makeScene + makeRendererOptions ->
// formatViewArgs -> CLI11 again -> the same scene, the same renderer options and the same
// line. Exact equality throughout: the printed numbers round-trip.
#include <gtest/gtest.h>

#include <cstdio>

#include <CLI/CLI.hpp>

#include "cli/Options.h"
#include "core/Error.h"
#include "scene/ViewArgs.h"
#include "scene/ViewOptions.h"
#include "sort/Sorter.h"
#include "renderers/Builtin.h"

using namespace ptvr;
using namespace ptvr::scene;

namespace {

const bool kRegistered = (registerBuiltinRenderers(), true);

// Two tetrahedra sharing a face, two point arrays with different ranges.
TetMesh twoTets() {
  TetMesh m;
  m.setWorldPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1.5}});
  m.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  m.arrays = {{"a", {0.f, 0.25f, 0.5f, 0.75f, 1.f}}, {"b", {-2.f, 3.f, 1.f, 0.5f, 7.f}}};
  m.sourcePath = "two.vtu";
  return m;
}

struct Parsed {
  ViewOptions options;
  Scene scene;
  ViewArgs args;
};

// `line` as the command line of a render-like command (the mesh argument first).
Parsed parse(const TetMesh& mesh, const std::string& line) {
  CLI::App app;
  Parsed p;
  cli::addViewOptions(app, p.options);
  app.parse("two.vtu " + line, false);
  p.scene = makeScene(mesh, p.options);
  p.args = viewArgsOf(p.scene, p.options);
  p.args.scene = &p.scene;
  return p;
}

void expectSameScene(const Scene& a, const Scene& b, const std::string& line) {
  SCOPED_TRACE(line);
  EXPECT_EQ(a.mesh, b.mesh);
  EXPECT_EQ(a.array, b.array);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  const Camera& c = a.camera;
  const Camera& d = b.camera;
  EXPECT_EQ(c.position, d.position);
  EXPECT_EQ(c.focalPoint, d.focalPoint);
  EXPECT_EQ(c.transformUp(), d.transformUp());
  EXPECT_EQ(c.viewAngle, d.viewAngle);
  EXPECT_EQ(c.parallel, d.parallel);
  EXPECT_EQ(c.parallelScale, d.parallelScale);
  EXPECT_EQ(c.nearClip, d.nearClip);
  EXPECT_EQ(c.farClip, d.farClip);
  EXPECT_EQ(c.viewMatrix(), d.viewMatrix());
  EXPECT_EQ(a.tf.name, b.tf.name);
  EXPECT_EQ(a.tf.unitDistance(), b.tf.unitDistance());
  ASSERT_EQ(a.tf.nodes().size(), b.tf.nodes().size());
  for (std::size_t i = 0; i < a.tf.nodes().size(); ++i) {
    EXPECT_EQ(a.tf.nodes()[i].x, b.tf.nodes()[i].x) << "node " << i;
    EXPECT_EQ(a.tf.nodes()[i].rgb, b.tf.nodes()[i].rgb) << "node " << i;
    EXPECT_EQ(a.tf.nodes()[i].opacity, b.tf.nodes()[i].opacity) << "node " << i;
  }
  ASSERT_EQ(a.isoSurfaces.size(), b.isoSurfaces.size());
  for (std::size_t i = 0; i < a.isoSurfaces.size(); ++i) {
    EXPECT_EQ(a.isoSurfaces[i].value, b.isoSurfaces[i].value) << "iso " << i;
    EXPECT_EQ(a.isoSurfaces[i].color, b.isoSurfaces[i].color) << "iso " << i;
    EXPECT_EQ(a.isoSurfaces[i].opacity, b.isoSurfaces[i].opacity) << "iso " << i;
  }
  EXPECT_EQ(a.volume, b.volume);
  EXPECT_EQ(a.light.headlight, b.light.headlight);
  if (!a.light.headlight) {
    EXPECT_EQ(a.light.position, b.light.position);
  }
  EXPECT_EQ(a.light.ambient, b.light.ambient);
  EXPECT_EQ(a.light.diffuse, b.light.diffuse);
  EXPECT_EQ(a.light.specular, b.light.specular);
  EXPECT_EQ(a.light.shininess, b.light.shininess);
}

void expectSameRenderer(const ViewArgs& a, const ViewArgs& b, const std::string& line) {
  SCOPED_TRACE(line);
  EXPECT_EQ(a.renderer, b.renderer);
  EXPECT_EQ(a.rendererOptions.sorter, b.rendererOptions.sorter);
  EXPECT_EQ(a.rendererOptions.params, b.rendererOptions.params);
  EXPECT_EQ(a.rendererOptions.backend, b.rendererOptions.backend);
  EXPECT_EQ(a.rendererOptions.threads, b.rendererOptions.threads);
  EXPECT_EQ(a.background, b.background);
}

// A sorter that is not hapt's default, so that --sorter has to be written.
std::string otherSorter() {
  const std::string def = RendererRegistry::instance().entries().at("hapt").defaultSorter;
  for (const auto& n : sorterNames())
    if (n != def) return n;
  return def;
}

}  // namespace

TEST(ViewArgsTest, RoundTripsThroughTheCommandLine) {
  ASSERT_TRUE(kRegistered);
  const TetMesh mesh = twoTets();
  const std::vector<std::string> lines = {
      "",
      "--azimuth 33.3 --elevation 12.1 --zoom 1.7 --size 200,150 --tf viridis --scalar-range 0.1,0.9 "
      "--unit-distance 0.123456789 --iso '0.3:#ff8000:0.5,0.6,0.7:orange:1,0.45::0.25' "
      "--light 1,2,3.5:0.2,0.7,0.4,20 --cull off --integrate table --sorter " + otherSorter() +
          " --background 0.1,0.2,0.3",
      "--parallel --parallel-scale 0.7 --elevation 89 --array b --light none --volume off --iso 0.5 "
      "--renderer reference --threads 3",
      "--array b --tf viridis --view-angle 41.5 --clipping-range 0.5,9.25 --light headlight:0.1,0.2,0.3,4",
      "--camera-position 3,-2,5 --focal-point 0.5,0.5,0.5 --view-up 0,0,1 --size 64x48 --interp hapt",
  };
  for (const auto& line : lines) {
    const Parsed first = parse(mesh, line);
    const std::string printed = formatViewArgs(first.args);
    const Parsed second = parse(mesh, printed);
    expectSameScene(first.scene, second.scene, line + "\n -> " + printed);
    expectSameRenderer(first.args, second.args, line + "\n -> " + printed);
    EXPECT_EQ(formatViewArgs(second.args), printed) << line;
  }
}

TEST(ViewArgsTest, WritesWhatDiffersFromTheDefaults) {
  const TetMesh mesh = twoTets();
  const std::string plain = formatViewArgs(parse(mesh, "").args);
  EXPECT_EQ(plain.rfind("--camera-position ", 0), 0u) << plain;
  EXPECT_NE(plain.find(" --size 512,512"), std::string::npos) << plain;
  for (const char* absent : {"--tf", "--array", "--scalar-range", "--unit-distance", "--iso", "--light",
                             "--volume", "--renderer", "--sorter", "--cull", "--background"})
    EXPECT_EQ(plain.find(absent), std::string::npos) << absent << " in " << plain;

  // A named renderer's parameter at its declared default is left out; another value is
  // written. Under `auto` (no --renderer) an option given is written even at a default,
  // since it steers the choice (--cull is hapt's).
  const std::string hapt = formatViewArgs(parse(mesh, "--renderer hapt").args);
  EXPECT_NE(hapt.find(" --renderer hapt"), std::string::npos) << hapt;
  EXPECT_EQ(formatViewArgs(parse(mesh, "--renderer hapt --cull on --interp exact").args), hapt);
  const std::string off = formatViewArgs(parse(mesh, "--renderer hapt --cull off").args);
  EXPECT_NE(off.find(" --cull off"), std::string::npos) << off;
  const std::string steered = formatViewArgs(parse(mesh, "--cull on").args);
  EXPECT_NE(steered.find(" --cull on"), std::string::npos) << steered;
  EXPECT_EQ(steered.find("--renderer"), std::string::npos) << steered;
  // A parameter the renderer does not declare (set for another one) is not written.
  EXPECT_EQ(formatViewArgs(parse(mesh, "--renderer reference").args).find("--cull"), std::string::npos);

  const std::string range = formatViewArgs(parse(mesh, "--scalar-range 0.25,0.5 --tf viridis").args);
  EXPECT_NE(range.find(" --tf viridis --scalar-range 0.25,0.5"), std::string::npos) << range;
  EXPECT_NE(formatViewArgs(parse(mesh, "--iso 0.3:orange").args).find(" --iso 0.3:orange"), std::string::npos);
}

TEST(ViewArgsTest, SeriesWritesTheRangeAndUnitDistance) {
  const TetMesh mesh = twoTets();
  Parsed p = parse(mesh, "");
  p.args.series = true;
  const std::string line = formatViewArgs(p.args);
  EXPECT_NE(line.find(" --scalar-range 0,1 --unit-distance "), std::string::npos) << line;
}

TEST(ViewArgsTest, CamerasRoundTrip) {
  // makeScene's orthogonalizeViewUp() is not exact on an orthogonal view-up (it may move
  // it by an ulp): cameraArgs writes one that reads back. Many orbits, perspective and
  // parallel, each read back to the same camera and the same line.
  const TetMesh mesh = twoTets();
  int moved = 0;
  for (int i = 0; i < 200; ++i) {
    const std::string line = "--azimuth " + std::to_string(i * 7.31) + " --elevation " +
                             std::to_string(-85.0 + i * 0.853) + (i % 3 == 0 ? " --parallel" : "");
    const Parsed first = parse(mesh, line);
    const std::string printed = formatViewArgs(first.args);
    const Parsed second = parse(mesh, printed);
    expectSameScene(first.scene, second.scene, line + "\n -> " + printed);
    EXPECT_EQ(formatViewArgs(second.args), printed) << line;
    const glm::dvec3 up = first.scene.camera.transformUp();
    char upText[128];
    std::snprintf(upText, sizeof upText, " --view-up %.17g,%.17g,%.17g ", up.x, up.y, up.z);
    moved += cameraArgs(first.scene.camera).find(upText) == std::string::npos;
  }
  // Not a requirement, a sign that the case the search is for occurs at all.
  std::printf("view-ups written off by an ulp to read back: %d of 200\n", moved);
}

TEST(ViewArgsTest, QuotesForTheShell) {
  EXPECT_EQ(shellQuote("viridis"), "viridis");
  EXPECT_EQ(shellQuote("a/b-c_1.json"), "a/b-c_1.json");
  EXPECT_EQ(shellQuote("0.3:#ff8000"), "'0.3:#ff8000'");
  EXPECT_EQ(shellQuote("my tf.json"), "'my tf.json'");
  EXPECT_EQ(shellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(shellQuote(""), "''");
}

TEST(ViewArgsTest, UnknownRendererIsNamed) {
  const TetMesh mesh = twoTets();
  Parsed p = parse(mesh, "");
  p.args.renderer = "nope";
  try {
    formatViewArgs(p.args);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "formatViewArgs: unknown renderer 'nope'");
  }
}
