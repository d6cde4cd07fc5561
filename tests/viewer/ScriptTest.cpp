// The viewer's script parser: every action, and errors that name the file and line.
#include <gtest/gtest.h>

#include "core/Error.h"
#include "viewer/Script.h"
#include "TestRenderers.h"

using namespace ptvr;
using namespace ptvr::viewer;
using K = ScriptAction::Kind;

namespace {
const RendererEntries kRenderers = test::testRenderers();
}  // namespace

TEST(ScriptTest, ParsesEveryAction) {
  const auto a = parseScript(
      "# a comment\n"
      "orbit 30 -12.5\n"
      "\n"
      "zoom 1.5\n"
      "pan 0.1 -0.2\n"
      "reset\n"
      "set tf viridis\n"
      "set sorter radix\n"
      "set opacity 2\n"
      "wait-frames 3\n"
      "screenshot out.png\n"
      "window-shot win.png\n"
      "camera-out\n"
      "quit\n",
      "s.txt", kRenderers);
  ASSERT_EQ(a.size(), 12u);
  EXPECT_EQ(a[0].kind, K::Orbit);
  EXPECT_EQ(a[0].a, 30);
  EXPECT_EQ(a[0].b, -12.5);
  EXPECT_EQ(a[0].where, "s.txt:2");
  EXPECT_EQ(a[1].kind, K::Zoom);
  EXPECT_EQ(a[1].a, 1.5);
  EXPECT_EQ(a[2].kind, K::Pan);
  EXPECT_EQ(a[2].b, -0.2);
  EXPECT_EQ(a[3].kind, K::Reset);
  EXPECT_EQ(a[4].kind, K::Set);
  EXPECT_EQ(a[4].key, "tf");
  EXPECT_EQ(a[4].text, "viridis");
  EXPECT_EQ(a[5].key, "sorter");
  EXPECT_EQ(a[6].a, 2.0);
  EXPECT_EQ(a[7].kind, K::WaitFrames);
  EXPECT_EQ(a[7].a, 3);
  EXPECT_EQ(a[8].kind, K::Screenshot);
  EXPECT_EQ(a[8].text, "out.png");
  EXPECT_EQ(a[9].kind, K::WindowShot);
  EXPECT_EQ(a[10].kind, K::CameraOut);
  EXPECT_EQ(a[11].kind, K::Quit);
  EXPECT_EQ(a[11].where, "s.txt:14");
}

namespace {
std::string errorOf(const std::string& text) {
  try {
    parseScript(text, "s.txt", kRenderers);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(ScriptTest, ErrorsNameFileAndLine) {
  EXPECT_EQ(errorOf("reset\nspin 3\n"),
            "s.txt:2: unknown action 'spin'; valid: orbit, zoom, pan, reset, set, tf, step, play, "
            "wait-frames, screenshot, window-shot, camera-out, quit");
  EXPECT_EQ(errorOf("orbit 1\n"), "s.txt:1: orbit takes 2 arguments: orbit DAZ DEL (degrees)");
  EXPECT_EQ(errorOf("\n\norbit 1 x\n"), "s.txt:3: orbit: 'x' is not a finite number");
  EXPECT_EQ(errorOf("zoom 0\n"), "s.txt:1: zoom: the factor must be positive, got 0");
  EXPECT_EQ(errorOf("wait-frames 1.5\n"),
            "s.txt:1: wait-frames: N must be a whole number in 0..1000000, got 1.5");
  EXPECT_EQ(errorOf("set colour red\n"),
            "s.txt:1: set: unknown key 'colour'; valid: tf, sorter, renderer, interp, integrate, "
            "cull, opacity, moving, iso, light, volume, loop");
  EXPECT_EQ(errorOf("set moving maybe\n"), "s.txt:1: set moving: expected on or off, got 'maybe'");
  EXPECT_EQ(errorOf("set volume maybe\n"), "s.txt:1: set volume: expected on or off, got 'maybe'");
  EXPECT_EQ(errorOf("set iso 0.5:mauve\n").rfind("s.txt:1: set iso: '0.5:mauve': item 1", 0), 0u)
      << errorOf("set iso 0.5:mauve\n");
  EXPECT_EQ(errorOf("set light 1,2\n").rfind("s.txt:1: set light: '1,2'", 0), 0u)
      << errorOf("set light 1,2\n");
  EXPECT_EQ(errorOf("set iso none\nset iso 0.2,0.4:red\nset light headlight\n"), "no error");
  EXPECT_EQ(errorOf("screenshot\n"), "s.txt:1: screenshot takes 1 argument: screenshot PATH");
  EXPECT_EQ(errorOf("quit now\n"), "s.txt:1: quit takes 0 arguments: quit");
}

TEST(ScriptTest, ParsesTimeSeriesActions) {
  const auto a = parseScript("step 3\nplay 5\nset loop off\nset loop on\nstep 0\n", "t.txt", kRenderers);
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a[0].kind, K::Step);
  EXPECT_EQ(a[0].a, 3);
  EXPECT_EQ(a[0].where, "t.txt:1");
  EXPECT_EQ(a[1].kind, K::Play);
  EXPECT_EQ(a[1].a, 5);
  EXPECT_EQ(a[2].kind, K::Set);
  EXPECT_EQ(a[2].key, "loop");
  EXPECT_EQ(a[2].text, "off");
  EXPECT_EQ(a[3].text, "on");
  EXPECT_EQ(a[4].a, 0);
}

TEST(ScriptTest, TimeSeriesErrorsNameFileAndLine) {
  EXPECT_EQ(errorOf("step\n"), "s.txt:1: step takes 1 argument: step K (a step of the series, 0-based)");
  EXPECT_EQ(errorOf("play 1 2\n"), "s.txt:1: play takes 1 argument: play N (steps)");
  EXPECT_EQ(errorOf("reset\nstep -1\n"), "s.txt:2: step: K must be a whole number in 0..1000000000, got -1");
  EXPECT_EQ(errorOf("play 2.5\n"), "s.txt:1: play: N must be a whole number in 0..1000000000, got 2.5");
  EXPECT_EQ(errorOf("step two\n"), "s.txt:1: step: 'two' is not a finite number");
  EXPECT_EQ(errorOf("set loop yes\n"), "s.txt:1: set loop: expected on or off, got 'yes'");
}

TEST(ScriptTest, MissingFileIsNamed) {
  try {
    readScript("/nonexistent/s.txt", kRenderers);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "readScript: /nonexistent/s.txt: cannot open the file");
  }
}

// The renderer parameters `set` takes are the declared ones, each checked against its
// declared values before the window opens.
TEST(ScriptTest, RendererParametersComeFromTheDeclaration) {
  const auto a = parseScript("set cull off\nset interp hapt\nset integrate preint\n", "p.txt", kRenderers);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].key, "cull");
  EXPECT_EQ(a[0].text, "off");
  EXPECT_EQ(errorOf("set cull maybe\n"), "s.txt:1: set cull: unknown value 'maybe'; valid: on, off");
  EXPECT_EQ(errorOf("set integrate fast\n"),
            "s.txt:1: set integrate: unknown value 'fast'; valid: ppi, table, preint, linear");
  EXPECT_EQ(errorOf("set opacity x\n"), "s.txt:1: set opacity: 'x' is not a finite number");
  EXPECT_EQ(errorOf("set opacity -1\n"), "s.txt:1: set opacity: the scale must be positive, got -1");

  // Without a renderer that declares them, they are no keys at all.
  const RendererEntries none;
  EXPECT_EQ(scriptSetKeys(none),
            (std::vector<std::string>{"tf", "sorter", "renderer", "opacity", "moving", "iso", "light", "volume",
                                      "loop"}));
  EXPECT_THROW(parseScript("set cull off\n", "s.txt", none), Error);
}
