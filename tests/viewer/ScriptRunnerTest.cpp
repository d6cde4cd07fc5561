// The script runner without a window: actions reach the view state and the host in
// order, one per tick; wait-frames holds the script; errors name the line.
#include <gtest/gtest.h>

#include "TestRenderers.h"
#include "core/Error.h"
#include "viewer/ScriptRunner.h"
#include "io/TransferFunctionFile.h"

using namespace ptvr;
using namespace ptvr::viewer;

namespace {

TetMesh oneTet() {
  TetMesh m;
  m.setWorldPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  m.tets = {{0, 1, 2, 3}};
  m.arrays = {{"a", {0.f, 0.25f, 0.5f, 1.f}}};
  return m;
}

// Records what the runner asks of the viewer; set() goes to the state as the viewer's does.
struct Host : ScriptHost {
  explicit Host(ViewState& s) : state(s) {}
  void set(const std::string& key, const std::string& value) override {
    log.push_back("set " + key + " " + value);
    state.set(key, value);
  }
  void apply(Changes c) override { log.push_back("apply " + std::to_string(c)); }
  void screenshot(const std::string& path) override { log.push_back("screenshot " + path); }
  void windowShot(const std::string& path) override { log.push_back("window-shot " + path); }
  void cameraOut() override { log.push_back("camera-out"); }
  void loadTf(const std::string& path, const std::string& name) override {
    log.push_back("load " + path + " " + name);
  }
  void quit() override { log.push_back("quit"); }
  ViewState& state;
  std::vector<std::string> log;
};

struct Session {
  RendererEntries renderers = test::testRenderers();
  TetMesh mesh = oneTet();
  ViewState state = make();
  Host host{state};
  FrameScheduler frames;

  ViewState make() {
    ViewStart start;
    start.scene.mesh = &mesh;
    start.scene.camera = Camera::reset(mesh.bounds());
    start.scene.tf = loadTransferFunction("default");
    start.defaultCamera = start.scene.camera;
    start.renderer = "gpu";
    return ViewState(start, ViewChoices{&renderers, {"radix"}});
  }
  // Ticks until the script has nothing ready; returns the ticks taken.
  int runAll(ScriptRunner& r) {
    int ticks = 0;
    while (r.ready(nullptr, frames) && ticks < 100) {
      r.tick(state, nullptr, frames, host);
      ++ticks;
    }
    return ticks;
  }
};

}  // namespace

TEST(ScriptRunnerTest, ActionsReachTheStateAndTheHostInOrder) {
  Session s;
  ScriptRunner r(parseScript("set cull off\norbit 10 5\nwait-frames 2\nscreenshot a.png\ncamera-out\nquit\n",
                             "s.txt", s.renderers));
  // One action per tick, and two ticks held by wait-frames.
  EXPECT_EQ(s.runAll(r), 8);
  EXPECT_EQ(s.host.log, (std::vector<std::string>{"set cull off", "apply " + std::to_string(kImage),
                                                   "screenshot a.png", "camera-out", "quit"}));
  EXPECT_EQ(s.state.rendererOptions().params.at("cull"), "off");
  EXPECT_FALSE(r.ready(nullptr, s.frames));
}

TEST(ScriptRunnerTest, ErrorsWhileRunningNameTheLine) {
  Session s;
  ScriptRunner r(parseScript("reset\nstep 2\n", "s.txt", s.renderers));
  r.tick(s.state, nullptr, s.frames, s.host);
  try {
    r.tick(s.state, nullptr, s.frames, s.host);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "s.txt:2: step: the viewer shows one mesh, not a time series");
  }
  ScriptRunner bad(parseScript("set sorter bogo\n", "b.txt", s.renderers));
  try {
    bad.tick(s.state, nullptr, s.frames, s.host);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "b.txt:1: sorter: unknown sorter 'bogo'; valid: radix");
  }
}

// `tf` edits go to the state (and the host carries out what changed); `tf load` goes to
// the host, which loads the way the panel does (a bad file: a message, the session goes on).
TEST(ScriptRunnerTest, TfEditsReachTheStateAndLoadsTheHost) {
  Session s;
  const std::size_t n = s.state.tfNodes().opacity.size();
  ScriptRunner r(parseScript("tf add 0.5 0.25\ntf load list.json Cool to Warm\n", "s.txt", s.renderers));
  EXPECT_EQ(s.runAll(r), 2);
  EXPECT_EQ(s.state.tfNodes().opacity.size(), n + 1);
  EXPECT_EQ(s.host.log, (std::vector<std::string>{"apply " + std::to_string(kImage), "load list.json Cool to Warm"}));
}
