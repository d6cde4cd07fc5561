// The transfer-function editor without a window (viewer/TfEdit.h, ViewState's editing):
// a script's `tf` actions parse and edit the nodes in data units, each edit is one undo
// step, a drag stays one step, saving makes the file the view's --tf, and a bad preset
// leaves the previous function with a message.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "../common/ErrorChecks.h"
#include "TestRenderers.h"
#include "core/Error.h"
#include "io/TransferFunctionFile.h"
#include "viewer/Script.h"
#include "viewer/ViewState.h"

using namespace ptvr;
using namespace ptvr::viewer;

namespace {

struct Fixture {
  RendererEntries entries = viewer::test::testRenderers();
  TetMesh mesh;
  ViewState state = make();

  ViewState make() {
    mesh.setWorldPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
    mesh.tets = {{0, 1, 2, 3}};
    mesh.arrays = {{"a", {10.f, 12.f, 15.f, 20.f}}};
    ViewStart start;
    start.scene.mesh = &mesh;
    start.scene.camera = Camera::reset(mesh.bounds());
    start.scene.tf = loadTransferFunction("default");
    start.scene.tf.rescale(10, 20);
    start.defaultCamera = start.scene.camera;
    start.renderer = "gpu";
    return ViewState(start, ViewChoices{&entries, {"radix"}});
  }
};

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::path(PTVR_TEST_OUTPUT) / "viewer_tf_edit";
  std::filesystem::create_directories(dir);
  return dir / name;
}

TfEdit edit(const std::string& words) {
  std::vector<std::string> w;
  std::istringstream in(words);
  for (std::string s; in >> s;) w.push_back(s);
  return parseTfEdit(w);
}

}  // namespace

TEST(TfEditTest, ParsesEveryAction) {
  EXPECT_EQ(edit("add 0.5 0.2").op, TfEdit::Op::Add);
  EXPECT_EQ(edit("move 2 0.5 0.2").index, 2u);
  EXPECT_EQ(edit("remove 1").op, TfEdit::Op::Remove);
  EXPECT_EQ(edit("color 0.5 #ff8000").rgb, glm::dvec3(1.0, 128.0 / 255.0, 0.0));
  EXPECT_EQ(edit("space CIELAB").space, TransferFunction::ColorSpace::CIEDE2000);
  EXPECT_EQ(edit("save x.json").path, "x.json");
  ptvr::test::expectError([] { edit("add 0.5"); }, {"tf add takes 2"});
  ptvr::test::expectError([] { edit("add 0.5 -1"); }, {"opacity", "≥ 0"});
  ptvr::test::expectError([] { edit("move 1.5 0 0"); }, {"whole number"});
  ptvr::test::expectError([] { edit("color 0 #zz0000"); }, {"tf color"});
  ptvr::test::expectError([] { edit("space XYZ"); }, {"CIELAB", "Diverging"});
  ptvr::test::expectError([] { edit("frobnicate"); }, {"unknown action 'frobnicate'", "add S A"});
  // In a script, with the file and line.
  const auto actions = parseScript("tf add 12 0.5\ntf save out.json\n", "s.txt", viewer::test::testRenderers());
  ASSERT_EQ(actions.size(), 2u);
  EXPECT_EQ(actions[0].kind, ScriptAction::Kind::Tf);
  ptvr::test::expectError([] { parseScript("orbit 1 2\ntf move x 1 1\n", "s.txt", viewer::test::testRenderers()); },
                    {"s.txt:2", "tf move"});
}

TEST(TfEditTest, EditsInDataUnitsAndUndoes) {
  Fixture f;
  const TransferFunctionNodes start = f.state.tfNodes();
  EXPECT_EQ(start.lo(), 10.0);
  EXPECT_EQ(start.hi(), 20.0);
  const std::size_t n = start.opacity.size();
  EXPECT_EQ(f.state.editTf(edit("add 15 0.75")), kImage);
  EXPECT_TRUE(f.state.tfEdited());
  ASSERT_EQ(f.state.tfNodes().opacity.size(), n + 1);
  EXPECT_NEAR(f.state.scene().tf.evaluate(15).a, 0.75, 1e-12);  // the point is on the curve
  // Moves stay between the neighbours; the index is the point's x order.
  std::size_t i = 0;
  while (f.state.tfNodes().opacity[i].x != 15) ++i;
  f.state.editTf(edit("move " + std::to_string(i) + " 16 0.25"));
  EXPECT_NEAR(f.state.scene().tf.evaluate(16).a, 0.25, 1e-12);
  f.state.editTf(edit("color 13 #00ff00"));
  EXPECT_NEAR(f.state.scene().tf.evaluate(13).g, 1.0, 1e-9);
  f.state.editTf(edit("remove " + std::to_string(i)));
  EXPECT_EQ(f.state.tfNodes().opacity.size(), n);
  ptvr::test::expectError([&] { f.state.editTf(edit("remove 99")); }, {"no opacity point 99"});
  // Four edits, four undos back to the start; redo forward again.
  for (int k = 0; k < 4; ++k) f.state.undoTf();
  EXPECT_EQ(f.state.tfNodes(), start);
  ptvr::test::expectError([&] { f.state.undoTf(); }, {"nothing to undo"});
  f.state.redoTf();
  EXPECT_EQ(f.state.tfNodes().opacity.size(), n + 1);
}

TEST(TfEditTest, ADragIsOneHistoryStep) {
  Fixture f;
  const TransferFunctionNodes start = f.state.tfNodes();
  for (int k = 0; k < 5; ++k) {
    TransferFunctionNodes n = f.state.tfNodes();
    n.opacity.back().opacity = 0.1 * k;
    f.state.setTfNodes(n, /*continues=*/k > 0);
  }
  f.state.undoTf();
  EXPECT_EQ(f.state.tfNodes(), start);
  EXPECT_FALSE(f.state.canUndoTf());
}

TEST(TfEditTest, SaveMakesTheFileTheViewsTf) {
  Fixture f;
  f.state.editTf(edit("add 14 0.6"));
  const std::string path = scratch("saved.json").string();
  f.state.editTf(edit("save " + path));
  EXPECT_FALSE(f.state.tfEdited());
  EXPECT_EQ(f.state.viewArgs(false).tf, path);
  // The file holds the function in data units: read back, it is the view's.
  EXPECT_EQ(readParaViewPresetNodes(path), f.state.tfNodes());
  EXPECT_EQ(readParaViewPreset(path).nodes(), f.state.tfNodes().build().nodes());
}

// Malformed, empty, NaN-valued and unsorted presets: an Error with a message for the
// panel, and the previous function stays.
TEST(TfEditTest, BadPresetKeepsThePreviousFunction) {
  Fixture f;
  f.state.editTf(edit("add 14 0.6"));
  const auto before = f.state.tfNodes();
  const std::pair<const char*, const char*> bad[] = {
      {"malformed.json", R"({"RGBPoints": [0, 0, 0)"},
      {"empty.json", ""},
      {"nan.json", R"({"RGBPoints": [0, NaN, 0, 0, 1, 1, 1, 1]})"},
      {"unsorted.json", R"({"RGBPoints": [1, 0, 0, 0, 0, 1, 1, 1]})"},
  };
  for (const auto& [name, text] : bad) {
    SCOPED_TRACE(name);
    const std::string path = scratch(name).string();
    std::ofstream(path) << text;
    ptvr::test::expectError([&] { f.state.set("tf", path); }, {path});
    EXPECT_EQ(f.state.tfNodes(), before);
  }
}

// A list file (as ParaView exports several presets): `tf load FILE NAME` picks one by its
// Name, spaces included; since --tf would read the first, the view counts it as edited
// (camera-out saves it). An unknown Name lists the ones the file has and changes nothing.
TEST(TfEditTest, LoadPicksAPresetOfAListFileByName) {
  Fixture f;
  const std::string path = scratch("list.json").string();
  std::ofstream(path) << R"([{"Name": "first", "RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1]},
                             {"Name": "Blue Two", "ColorSpace": "Lab", "RGBPoints": [0, 0, 0, 1, 1, 0, 0, 1],
                              "Points": [0, 0, 0.5, 0, 1, 0.5, 0.5, 0]}])";
  const TfEdit e = edit("load " + path + " Blue Two");
  EXPECT_EQ(e.name, "Blue Two");
  f.state.editTf(e);
  EXPECT_EQ(f.state.tfNodes().space, TransferFunction::ColorSpace::Lab);
  EXPECT_NEAR(f.state.scene().tf.evaluate(20).a, 0.5, 1e-12);  // the range stays the view's
  EXPECT_TRUE(f.state.tfEdited());
  const auto before = f.state.tfNodes();
  ptvr::test::expectError([&] { f.state.editTf(edit("load " + path + " nope")); }, {"'first', 'Blue Two'"});
  EXPECT_EQ(f.state.tfNodes(), before);
  f.state.editTf(edit("load " + path));  // no Name: the first, which --tf reads
  EXPECT_FALSE(f.state.tfEdited());
  EXPECT_EQ(f.state.viewArgs(false).tf, path);
}

// "visible range": the mapped array's range over the vertices inside the view; the whole
// range when none is inside.
TEST(TfEditTest, VisibleRangeIsTheRangeInsideTheView) {
  RendererEntries entries = viewer::test::testRenderers();
  TetMesh mesh;
  // Two tets far apart along x: values 1..4 near x = 0, 50..80 near x = 100.
  mesh.setWorldPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                          {100, 0, 0}, {101, 0, 0}, {100, 1, 0}, {100, 0, 1}});
  mesh.tets = {{0, 1, 2, 3}, {4, 5, 6, 7}};
  mesh.arrays = {{"a", {1.f, 2.f, 3.f, 4.f, 50.f, 60.f, 70.f, 80.f}}};
  auto viewFrom = [&](const Camera& camera) {
    ViewStart start;
    start.scene.mesh = &mesh;
    start.scene.camera = camera;
    start.scene.tf = loadTransferFunction("default");
    start.scene.tf.rescale(1, 80);
    start.defaultCamera = camera;
    start.renderer = "gpu";
    ViewState state(start, ViewChoices{&entries, {"radix"}});
    state.setRangeToVisible();
    return std::pair(state.rangeLo(), state.rangeHi());
  };
  EXPECT_EQ(viewFrom(Camera::reset(mesh.bounds())), std::pair(1.0, 80.0));  // all in view
  Camera near;  // 10 units above the first tet, a 10° view: x in about [-0.6, 1.2]
  near.position = {0.3, 0.3, 10};
  near.focalPoint = {0.3, 0.3, 0};
  near.viewAngle = 10;
  near.resetClippingRange(mesh.bounds());
  EXPECT_EQ(viewFrom(near), std::pair(1.0, 4.0));
  Camera away = near;  // looking away from the mesh: nothing inside, the whole range
  away.focalPoint = {0.3, 0.3, 20};
  away.resetClippingRange(mesh.bounds());
  EXPECT_EQ(viewFrom(away), std::pair(1.0, 80.0));
}
