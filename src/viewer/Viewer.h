#pragma once
// `ptvr view`: an interactive window over one mesh. Each frame is rendered through the
// renderer registry (the same Renderer `ptvr render` uses, so the picture equals the
// headless render of the same view by construction), composited over the background and
// shown in a GLFW window, with a Dear ImGui panel on top. Renders on demand only.
//
// Over a time series (io/Series.h) the panel gets time controls (play/pause, step,
// loop, a scrub slider). Steps are decoded ahead on a thread of their own (StepLoader)
// and the render loop never waits for one: a step is shown once it is decoded, its
// scalars replacing those of the viewer's one TetMesh (PointArray::revision bumped, so
// renderers upload only the scalars); a step with another topology gets a new mesh, as
// in play/Player.
//
// The parts, one per file: ViewState (what is shown, and the one set() the panel and
// scripts share), SeriesPlayback, Panel, ScriptRunner; Viewer.cpp keeps the window, the
// event loop, rendering and input.
#include <string>

#include <glm/vec3.hpp>

#include "core/Camera.h"
#include "render/Renderer.h"
#include "render/Scene.h"

namespace ptvr {
class Series;
}

namespace ptvr::viewer {

struct ViewerConfig {
  std::string title;        // the window title (the mesh file)
  Scene start;              // the start view: makeScene() with the CLI options
  Camera defaultCamera;     // key `r`: makeScene()'s camera without camera options
  std::string tfName;       // --tf as given (a preset name or a file)
  bool arrayGiven = false;  // --array named the array (the mesh need not start with the file's first)
  std::string renderer;     // registry name
  RendererOptions rendererOptions;
  glm::vec3 background{0, 0, 0};
  double interactiveScale = 0.5;  // image scale while the camera moves (1 = off)
  std::string scriptPath;         // --script: a scripted session (Script.h)
  bool cameraOut = false;         // print the view as `ptvr render` options at exit
  std::string screenshotPrefix = "ptvr-view";  // key `s` writes <prefix>-<n>.png
  bool stats = false;             // print every frame's stats on stderr
  // A time series to play (must outlive the viewer; null: one mesh, start.mesh). The
  // viewer then shows its own copy of series->base() (one array); start.mesh is unused.
  const Series* series = nullptr;
  // Transfer-function range over the series, as `ptvr play --tf-range`: "first" and
  // "fixed" keep start.tf's range (makeScene fitted it), "global" rescales it to
  // min..max over every step once a background scan has read them (scripts wait for it).
  std::string tfRange = "first";
};

// The key bindings, one per line (printed by `h`).
std::string keyBindings();

// Opens the window and runs until closed, `q`/Escape or a script's `quit`. Returns the
// exit status; throws Error (script errors name the file and line).
int runViewer(const ViewerConfig& config);

}  // namespace ptvr::viewer
