// `ptvr view`: the interactive viewer over the same options as `ptvr render`, on one
// mesh or on a time series given as `ptvr play` takes it.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/Commands.h"
#include "cli/Options.h"
#include "core/Error.h"
#include "core/JoinNames.h"
#include "io/Series.h"
#include "viewer/Script.h"
#include "viewer/Viewer.h"

namespace ptvr::cli {

namespace {
struct ViewCommandOptions {
  std::string script;
  bool cameraOut = false;
  double interactiveScale = 0.5;
  std::string screenshotPrefix = "ptvr-view";
  std::string tfRange = "first";
};

// Whether a file whose name holds digits has a numbered sibling: the last run of digits
// in its stem replaced by other digits (as Series::open numbers files).
bool hasNumberedSibling(const std::filesystem::path& file) {
  const std::string stem = file.stem().string();
  const std::size_t last = stem.find_last_of("0123456789");
  if (last == std::string::npos) return false;
  std::size_t first = last;
  while (first > 0 && std::isdigit(static_cast<unsigned char>(stem[first - 1]))) --first;
  const std::string prefix = stem.substr(0, first);
  const std::string suffix = stem.substr(last + 1) + file.extension().string();
  const std::string self = file.filename().string();
  std::error_code ec;
  const auto dir = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name == self || name.size() <= prefix.size() + suffix.size()) continue;
    if (name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); })) return true;
  }
  return false;
}

// Whether the input names a series (opened as one, which reads its first step): a .pvd,
// a printf pattern, an array glob, or a file with numbered siblings. Anything else is
// one mesh, read with every array (the panel switches between them) and --time-step.
bool maybeSeries(const scene::MeshOptions& m) {
  namespace fs = std::filesystem;
  const std::string ext = fs::path(m.path).extension().string();
  if (ext == ".pvd" || ext == ".PVD") return true;
  if (m.array.find_first_of("*?[") != std::string::npos) return true;
  std::error_code ec;
  if (!fs::exists(m.path, ec)) {
    try {
      return parseNumberPattern(m.path).has_value();
    } catch (const Error&) {
      return false;  // no pattern either: loadMesh says the file is missing
    }
  }
  return hasNumberedSibling(m.path);
}

}  // namespace

Run addViewCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "view", "Interactive viewer (GLFW window, GL 4.5 core): orbit, pan, zoom, a control "
              "panel; each frame is rendered by --renderer exactly as `ptvr render` would. Also "
              "plays a time series, given as to `ptvr play` (a .pvd, numbered files, or one file "
              "with --array GLOB), with play/pause, step and scrub controls");
  auto view = std::make_shared<scene::ViewOptions>();
  auto o = std::make_shared<ViewCommandOptions>();
  addViewOptions(*cmd, *view);
  if (auto* mesh = cmd->get_option_no_throw("mesh"))
    mesh->description(std::string("The mesh, or a time series as `ptvr play` takes it: ") +
                      kSeriesForms);
  const char* vg = "Viewer";
  cmd->add_option("--script", o->script,
                  "Scripted session, one action per line: orbit DAZ DEL, zoom F, pan DX DY, reset, set " +
                      joinNames(viewer::scriptSetKeys(RendererRegistry::instance().entries()), "|") +
                      " VALUE, step K, play N (a series), wait-frames N, "
                      "tf add S A|move I S A|remove I|color S #rrggbb|color-move I S|color-remove I|space NAME|"
                      "undo|redo|save FILE|load FILE, "
                      "screenshot PATH, window-shot PATH, camera-out, quit")
      ->group(vg);
  cmd->add_flag("--camera-out", o->cameraOut,
                "At exit, print the view as `ptvr render` options on stdout: the camera, --size and "
                "every option that differs from its default (renderer parameters, transfer function, "
                "iso-surfaces, light, background), so that the line renders the same picture")
      ->group(vg);
  cmd->add_option("--interactive-scale", o->interactiveScale,
                  "Image scale while the camera moves, refined to full size when it stops (1 = off)")
      ->check(CLI::Range(0.05, 1.0))->capture_default_str()->group(vg);
  cmd->add_option("--screenshot-prefix", o->screenshotPrefix,
                  "Key `s` writes PREFIX-N.png (the renderer's image)")
      ->capture_default_str()->group(vg);
  cmd->add_option("--tf-range", o->tfRange,
                  "A series: the transfer-function range, as `ptvr play --tf-range`: first (fitted to "
                  "the first step that loads), fixed (the TF file's own range or --scalar-range), "
                  "global (min..max over every step, scanned in the background)")
      ->check(CLI::IsMember({"fixed", "first", "global"}))->capture_default_str()->group(vg);
  return [cmd, view, o]() -> int {
    if (!*cmd) return -1;
    viewer::ViewerConfig config;
    std::optional<Series> series;
    if (maybeSeries(view->mesh)) {
      series.emplace(Series::open(view->mesh.path, scene::seriesOptions(view->mesh)));
      // One file that is no collection: read it as a mesh (every array, --time-step).
      if (series->size() == 1 && series->kind() == Series::Kind::Single) series.reset();
    }
    std::optional<TetMesh> mesh;
    scene::ViewOptions v = *view;
    if (series) {
      if (view->mesh.timeStep != 0)
        throw Error("--time-step: a series is played by its steps; go to one with the panel or `step K`");
      for (const auto& n : series->notes()) std::cerr << "ptvr view: note: " << n << "\n";
      scene::checkTfRange(o->tfRange, view->tf);
      v.mesh.array.clear();  // the base holds the one mapped array
      config.series = &*series;
      config.tfRange = o->tfRange;
      config.title = series->spec() + " (" + std::to_string(series->size()) + " steps)";
    } else {
      mesh.emplace(scene::loadMesh(view->mesh, scene::ArraysNeeded::All));
      config.title = view->mesh.path;
    }
    const TetMesh& shown = series ? series->base() : *mesh;
    config.start = scene::makeScene(shown, v);
    scene::ViewOptions defaults = v;
    defaults.camera = scene::CameraOptions{};
    config.defaultCamera = scene::makeScene(shown, defaults).camera;
    config.tfName = view->tf.tf;
    // --array names the array the view shows, except a series' --array GLOB, whose matches
    // are the steps.
    config.arrayGiven = !view->mesh.array.empty() && view->mesh.array.find_first_of("*?[") == std::string::npos;
    scene::resolveRenderer(*view);
    if (!view->rendererChoice.empty())
      std::cerr << "ptvr view: renderer " << view->renderer << " (--renderer auto: " << view->rendererChoice << ")\n";
    config.renderer = view->renderer;
    config.rendererOptions = scene::makeRendererOptions(*view);
    config.background = glm::vec3(scene::parseBackground(view->background));
    config.interactiveScale = o->interactiveScale;
    config.scriptPath = o->script;
    config.cameraOut = o->cameraOut;
    config.screenshotPrefix = o->screenshotPrefix;
    config.stats = view->stats;
    return viewer::runViewer(config);
  };
}

}  // namespace ptvr::cli
