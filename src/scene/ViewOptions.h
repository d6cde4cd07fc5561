#pragma once
// The options every render-like front end shares (render, bench, play, view, and later
// Python): mesh input, scalar array, camera, transfer function, iso-surfaces, image size,
// renderer and its parameters. Plain data, filled by a front end (the CLI's is
// cli/Options.h, the bench's a scene file) and turned into a Scene by makeScene(); no
// global options object. Errors name the option at fault.
#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "core/MeshSummary.h"
#include "core/TetMesh.h"
#include "io/MeshReader.h"
#include "io/Series.h"
#include "render/Renderer.h"
#include "render/Scene.h"

namespace ptvr::scene {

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
  // A transfer function given as data (Python's ptvr.TransferFunction), used instead of
  // `tf`; `fitToData`: it is defined on [0,1] and fitted to the array's range, as a
  // shipped preset is. --scalar-range and --unit-distance apply to it as to a file's.
  std::optional<TransferFunction> function;
  bool fitToData = false;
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
  std::string renderer;  // filled with the default (`auto`) in addViewOptions
  // Why `auto` became `renderer` (resolveRenderer); empty when a renderer was named.
  std::string rendererChoice;
  RendererOptions rendererOptions;
  // Renderer parameters given (`--interp exact`: "interp" -> "exact"), only those given;
  // the keys are those the renderers declare (render/RendererParams.h).
  ParamValues rendererParams;
  std::string background = "0,0,0";
  bool stats = false;
};

// Which point arrays a command needs from the file. Without --array, `Mapped` reads only
// the one the scene maps (ReadOptions::firstArrayOnly: the first); `All` reads every
// array (info lists them, convert writes them, view switches between them). With
// --array, both read only that one.
enum class ArraysNeeded { All, Mapped };
TetMesh loadMesh(const MeshOptions& mesh, ArraysNeeded needed);
// How `play` and `view` open the mesh argument as a series (io/Series.h).
SeriesOptions seriesOptions(const MeshOptions& mesh);
// The checks `--tf-range fixed|first|global` needs against the transfer-function options:
// a shipped preset has no range of its own for `fixed`, and `global` contradicts an
// explicit --scalar-range. Throws Error naming the option.
void checkTfRange(const std::string& tfRange, const TfOptions& tf);
// Builds the scene for `mesh` from the options; throws Error naming the option at fault.
Scene makeScene(const TetMesh& mesh, const ViewOptions& view);
// The same for a mesh known by its summary (bricks on disk, bricks/BrickCache.h): the
// scene's mesh is null; the caller points Scene::bricks at the bricks.
Scene makeScene(const MeshSummary& summary, const ViewOptions& view);
// The renderer options the command line asked for, with rendererParams as
// RendererOptions::params (only those given: the renderer's defaults stand otherwise).
RendererOptions makeRendererOptions(const ViewOptions& view);

// `auto` (render/Renderer.h: kAutoRenderer): a plain run lets the registry's chooser pick.
std::string defaultRenderer();

// When view.renderer is `auto`: the chosen renderer in its place and the reason in
// view.rendererChoice. Front ends call it once, before anything looks the renderer up
// (FrameRenderer does it for render and Python). Throws the chooser's Error.
void resolveRenderer(ViewOptions& view);

}  // namespace ptvr::scene
