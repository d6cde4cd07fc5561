// The viewer's view state without a window: what set() and the typed setters change,
// what they report, and errors that name the key and list the valid values. The renderer
// declaration is the test's own (a renderer with hapt's three parameters and one without
// any), so no renderer is created.
#include <gtest/gtest.h>

#include "core/Error.h"
#include "TestRenderers.h"
#include "viewer/ViewState.h"
#include "io/TransferFunctionFile.h"

using namespace ptvr;
using namespace ptvr::viewer;

namespace {

TetMesh twoTets() {
  TetMesh m;
  m.setWorldPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1.5}});
  m.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  m.arrays = {{"a", {0.f, 0.25f, 0.5f, 0.75f, 1.f}}, {"b", {-2.f, 3.f, 1.f, 0.5f, 7.f}}};
  return m;
}

struct Fixture {
  RendererEntries entries = test::testRenderers();
  TetMesh mesh = twoTets();
  ViewState state = make();

  ViewState make() {
    ViewStart start;
    start.scene.mesh = &mesh;
    start.scene.camera = Camera::reset(mesh.bounds());
    start.scene.tf = loadTransferFunction("default");
    start.scene.tf.rescale(0, 1);
    start.defaultCamera = start.scene.camera;
    start.renderer = "gpu";
    return ViewState(start, ViewChoices{&entries, {"radix", "std"}});
  }
};

std::string errorOf(ViewState& s, const std::string& key, const std::string& value) {
  try {
    s.set(key, value);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

// The panel's cull combo called set("cull", ...), which had no branch for it: the value
// was dropped and the renderer kept culling.
TEST(ViewStateTest, CullReachesTheRendererOptions) {
  Fixture f;
  EXPECT_EQ(f.state.set("cull", "off"), kRenderer);
  EXPECT_EQ(f.state.rendererOptions().params.at("cull"), "off");
  EXPECT_EQ(f.state.rendererOptionsToCreate().params.at("cull"), "off");
  EXPECT_EQ(f.state.viewArgs(false).rendererOptions.params.at("cull"), "off");  // --camera-out
}

TEST(ViewStateTest, EveryDeclaredParameterIsSet) {
  Fixture f;
  for (const auto& p : f.entries.at("gpu").params)
    for (const auto& v : p.values) {
      EXPECT_EQ(f.state.set(p.key, v), kRenderer) << p.key;
      EXPECT_EQ(f.state.param(p.key), v) << p.key;
    }
}

TEST(ViewStateTest, UnknownKeysAndValuesListTheValidOnes) {
  Fixture f;
  EXPECT_EQ(errorOf(f.state, "colour", "red"),
            "set: unknown key 'colour'; valid: tf, sorter, renderer, interp, integrate, cull, opacity, "
            "moving, iso, light, volume, loop");
  EXPECT_EQ(errorOf(f.state, "cull", "maybe"), "set cull: unknown value 'maybe'; valid: on, off");
  EXPECT_EQ(errorOf(f.state, "sorter", "bogo"), "sorter: unknown sorter 'bogo'; valid: radix, std");
  EXPECT_EQ(errorOf(f.state, "renderer", "nope"), "renderer: unknown renderer 'nope'; valid: cpu, gpu");
  EXPECT_EQ(errorOf(f.state, "volume", "maybe"), "set volume: expected on or off, got 'maybe'");
  EXPECT_EQ(errorOf(f.state, "opacity", "0"), "set opacity: the scale must be positive, got 0");
  EXPECT_EQ(errorOf(f.state, "loop", "yes"), "set loop: expected on or off, got 'yes'");
  // The typed setter checks the same declaration.
  try {
    f.state.setParam("cull", "sometimes");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "set cull: unknown value 'sometimes' for renderer gpu; valid: on, off");
  }
  EXPECT_THROW(f.state.setParam("speed", "fast"), Error);
  // Nothing changed on the way.
  EXPECT_TRUE(f.state.rendererOptions().params.empty());
  EXPECT_EQ(f.state.renderer(), "gpu");
}

TEST(ViewStateTest, ParametersStayForTheRendererThatDeclaresThem) {
  Fixture f;
  f.state.set("cull", "off");
  EXPECT_EQ(f.state.set("renderer", "cpu"), kRenderer);
  EXPECT_TRUE(f.state.rendererOptionsToCreate().params.empty());  // cpu declares none
  EXPECT_TRUE(f.state.rendererOptionsToCreate().sorter.empty());
  EXPECT_EQ(f.state.sorter(), "");
  f.state.set("cull", "on");  // still checked against the declaring renderer's values
  EXPECT_THROW(f.state.set("cull", "maybe"), Error);
  f.state.set("renderer", "gpu");
  EXPECT_EQ(f.state.rendererOptionsToCreate().params.at("cull"), "on");
  EXPECT_EQ(f.state.sorter(), "radix");
  f.state.set("sorter", "std");
  EXPECT_EQ(f.state.sorter(), "std");
}

TEST(ViewStateTest, EachSetterSaysWhatChanged) {
  Fixture f;
  EXPECT_EQ(f.state.set("tf", "viridis"), kImage);
  EXPECT_EQ(f.state.tfName(), "viridis");
  EXPECT_EQ(f.state.set("opacity", "2"), kImage);
  EXPECT_EQ(f.state.set("iso", "0.3,0.6:red"), kImage);
  EXPECT_EQ(f.state.scene().isoSurfaces.size(), 2u);
  EXPECT_EQ(f.state.set("iso", "none"), kImage);
  EXPECT_TRUE(f.state.scene().isoSurfaces.empty());
  EXPECT_EQ(f.state.set("light", "1,2,3"), kImage);
  EXPECT_FALSE(f.state.scene().light.headlight);
  EXPECT_EQ(f.state.set("volume", "off"), kImage);
  EXPECT_FALSE(f.state.scene().volume);
  EXPECT_EQ(f.state.set("loop", "off"), kLoop);
  EXPECT_FALSE(f.state.loop());
  EXPECT_EQ(f.state.set("moving", "on"), kMoving);
  EXPECT_TRUE(f.state.moving());
  EXPECT_EQ(f.state.setBackground({0.1f, 0.2f, 0.3f}), kComposite);
  EXPECT_EQ(f.state.setSize(512, 512), kNoChange);
  EXPECT_EQ(f.state.setSize(300, 200), kImage);
}

TEST(ViewStateTest, OpacityScaleDividesTheUnitDistance) {
  Fixture f;
  const double d = f.state.scene().tf.unitDistance();
  f.state.set("opacity", "4");
  EXPECT_EQ(f.state.scene().tf.unitDistance(), d / 4);
  f.state.setRange(-1, 3);
  EXPECT_EQ(f.state.scene().tf.lo(), -1);
  EXPECT_EQ(f.state.scene().tf.hi(), 3);
  EXPECT_EQ(f.state.scene().tf.unitDistance(), d / 4);
  EXPECT_THROW(f.state.setRange(2, 1), Error);
  f.state.setArray(1);  // fits the range to array b
  EXPECT_EQ(f.state.scene().array, 1u);
  EXPECT_EQ(f.state.scene().tf.lo(), -2);
  EXPECT_EQ(f.state.scene().tf.hi(), 7);
}

TEST(ViewStateTest, CameraMovesRefitTheClippingRange) {
  Fixture f;
  const Camera start = f.state.scene().camera;
  EXPECT_EQ(f.state.orbit(30, 10), kImage);
  EXPECT_NE(f.state.scene().camera.position, start.position);
  EXPECT_EQ(f.state.pan(0.1, 0), kImage);
  EXPECT_EQ(f.state.zoom(2), kImage);
  EXPECT_EQ(f.state.scene().camera.viewAngle, start.viewAngle / 2);
  EXPECT_EQ(f.state.resetCamera(), kImage);
  EXPECT_EQ(f.state.scene().camera.position, start.position);
}
