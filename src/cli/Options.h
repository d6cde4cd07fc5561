#pragma once
// The options every render-like command shares (render, later bench, play, view): mesh
// input, scalar array, camera, transfer function, image size, renderer and backend.
// They are plain data filled by CLI11 and turned into a Scene by makeScene(); no global
// options object.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <glm/vec3.hpp>

#include "core/TetMesh.h"
#include "io/MeshReader.h"
#include "io/Series.h"
#include "render/Renderer.h"
#include "render/Scene.h"

namespace ptvr::cli {

struct MeshOptions {
  std::string path;
  std::string qFile;
  std::string format;
  std::string array;
  int timeStep = 0;
  bool sanitize = false;  // --sanitize: repair what can be repaired (ReadOptions::sanitize)
};

struct CameraOptions {
  std::optional<std::string> position, focalPoint, viewUp, clippingRange;
  std::optional<double> viewAngle, parallelScale;
  double azimuth = 0, elevation = 0, zoom = 1;
  bool parallel = false;
};

struct TfOptions {
  std::string tf = "default";
  std::optional<std::string> scalarRange;
  std::optional<double> unitDistance;
};

struct IsoOptions {
  std::string iso;                  // --iso v1[:colour[:opacity]],…
  std::string light = "headlight";  // --light
  std::string volume = "on";        // --volume on|off (off: iso-surfaces only)
};

struct ViewOptions {
  MeshOptions mesh;
  CameraOptions camera;
  TfOptions tf;
  IsoOptions iso;
  std::string size = "512,512";
  std::string renderer;  // filled with the default in addViewOptions
  RendererOptions rendererOptions;
  std::string interp, integrate, cull;  // renderer modes, passed as RendererOptions::params
  std::string background = "0,0,0";
  bool stats = false;
};

// Adds the mesh positional argument and its options (--q, --format, --array, --time-step,
// --sanitize).
void addMeshOptions(CLI::App& app, MeshOptions& mesh);
// Adds every shared render option (camera, TF, size, renderer, backend, ...).
void addViewOptions(CLI::App& app, ViewOptions& view);

// Which point arrays a command needs from the file. Without --array, `Mapped` reads only
// the one the scene maps (ReadOptions::firstArrayOnly: the first); `All` reads every
// array (info lists them, convert writes them, view switches between them). With
// --array, both read only that one.
enum class ArraysNeeded { All, Mapped };
TetMesh loadMesh(const MeshOptions& mesh, ArraysNeeded needed);
// The forms of series `play` and `view` accept, for their --help.
inline constexpr const char* kSeriesForms =
    "a .pvd collection; a printf pattern (run_%04d.vtu); a file whose name ends in digits "
    "(run_0000.vtu: its numbered siblings); or one file whose arrays are the steps (--array GLOB)";
// How `play` and `view` open the mesh argument as a series (io/Series.h).
SeriesOptions seriesOptions(const MeshOptions& mesh);
// The checks `--tf-range fixed|first|global` needs against the transfer-function options:
// a shipped preset has no range of its own for `fixed`, and `global` contradicts an
// explicit --scalar-range. Throws Error naming the option.
void checkTfRange(const std::string& tfRange, const TfOptions& tf);
// Builds the scene for `mesh` from the options; throws Error naming the option at fault.
Scene makeScene(const TetMesh& mesh, const ViewOptions& view);
glm::dvec3 parseBackground(const std::string& text);
// The renderer options the command line asked for, with --interp/--integrate/--cull as
// RendererOptions::params (only those given: the renderer's defaults stand otherwise).
RendererOptions makeRendererOptions(const ViewOptions& view);

// "x,y,z" -> vector; throws Error naming `option`.
glm::dvec3 parseVec3(const std::string& option, const std::string& text);
std::pair<double, double> parsePair(const std::string& option, const std::string& text);
std::pair<int, int> parseSize(const std::string& option, const std::string& text);

std::string defaultRenderer();

}  // namespace ptvr::cli
