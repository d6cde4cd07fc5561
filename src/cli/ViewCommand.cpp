// `ptvr view`: the interactive viewer over the same options as `ptvr render`.
#include <memory>

#include "cli/Commands.h"
#include "cli/Options.h"
#include "core/Error.h"
#include "viewer/Viewer.h"

namespace ptvr::cli {

namespace {
struct ViewCommandOptions {
  std::string script;
  bool cameraOut = false;
  double interactiveScale = 0.5;
  std::string screenshotPrefix = "ptvr-view";
};
}  // namespace

Run addViewCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "view", "Interactive viewer (GLFW window, GL 4.5 core): orbit, pan, zoom, a control "
              "panel; each frame is rendered by --renderer exactly as `ptvr render` would");
  auto view = std::make_shared<ViewOptions>();
  auto o = std::make_shared<ViewCommandOptions>();
  addViewOptions(*cmd, *view);
  const char* vg = "Viewer";
  cmd->add_option("--script", o->script,
                  "Scripted session, one action per line: orbit DAZ DEL, zoom F, pan DX DY, reset, "
                  "set tf|sorter|renderer|interp|integrate|opacity|moving|iso|light|volume VALUE, "
                  "wait-frames N, "
                  "screenshot PATH, window-shot PATH, camera-out, quit")
      ->group(vg);
  cmd->add_flag("--camera-out", o->cameraOut,
                "At exit, print the current camera (and --size) as CLI options on stdout")
      ->group(vg);
  cmd->add_option("--interactive-scale", o->interactiveScale,
                  "Image scale while the camera moves, refined to full size when it stops (1 = off)")
      ->check(CLI::Range(0.05, 1.0))->capture_default_str()->group(vg);
  cmd->add_option("--screenshot-prefix", o->screenshotPrefix,
                  "Key `s` writes PREFIX-N.png (the renderer's image)")
      ->capture_default_str()->group(vg);
  return [cmd, view, o]() -> int {
    if (!*cmd) return -1;
    const TetMesh mesh = loadMesh(view->mesh);
    viewer::ViewerConfig config;
    config.title = view->mesh.path;
    config.start = makeScene(mesh, *view);
    ViewOptions defaults = *view;
    defaults.camera = CameraOptions{};
    config.defaultCamera = makeScene(mesh, defaults).camera;
    config.tfName = view->tf.tf;
    config.renderer = view->renderer;
    config.rendererOptions = makeRendererOptions(*view);
    config.background = glm::vec3(parseBackground(view->background));
    config.interactiveScale = o->interactiveScale;
    config.scriptPath = o->script;
    config.cameraOut = o->cameraOut;
    config.screenshotPrefix = o->screenshotPrefix;
    config.stats = view->stats;
    return viewer::runViewer(config);
  };
}

}  // namespace ptvr::cli
