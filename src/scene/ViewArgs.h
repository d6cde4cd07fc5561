#pragma once
// A view as `ptvr render` options: the way back from makeScene (ViewOptions.h) for what a
// front end can change interactively, so that `ptvr view --camera-out` (and a script's
// `camera-out`) ends with a line that renders the same picture headless.
//
// The camera and --size are always written; every other option only where it differs
// from what makeScene would make without it (a renderer parameter where it differs from
// the value its declaration lists first). Numbers read back to the same double: %.17g
// where CLI11 parses them (through long double; 17 digits survive the double rounding),
// the shortest exact text where ptvr's own parsers (strtod) do. Values that need it are
// quoted for a POSIX shell.
#include <string>

#include <glm/vec3.hpp>

#include "core/Camera.h"
#include "render/Renderer.h"
#include "render/Scene.h"
#include "scene/ViewOptions.h"

namespace ptvr::scene {

// What the line is made from: the Scene, and the choices a Scene does not record.
struct ViewArgs {
  const Scene* scene = nullptr;  // mesh, array, camera, tf, iso-surfaces, light, volume, size
  // --array was given, or the array switched: the mesh as loaded need not start with the
  // file's first array, so the array is named even when it is the mesh's first.
  bool arrayGiven = false;
  std::string tf = "default";  // --tf as given: a shipped preset or a file
  std::string renderer;        // a registry name
  RendererOptions rendererOptions;
  glm::vec3 background{0.0f};
  // The scene shows one step of a series: the transfer function's range and unit distance
  // belong to the session (the viewer keeps them from step to step), not to the step, so
  // they are written even where they equal this step's own; then a render of any step's
  // file uses them too.
  bool series = false;
};

// The ViewArgs of a scene makeScene(mesh, view) built, with the options it came from.
ViewArgs viewArgsOf(const Scene& scene, const ViewOptions& view);

// One line of options (no leading or trailing space). Throws Error naming the renderer when
// the registry does not know it.
std::string formatViewArgs(const ViewArgs& view);

// The camera as options that reproduce it exactly:
//   --camera-position x,y,z --focal-point x,y,z --view-up x,y,z --view-angle a
//   [--parallel --parallel-scale s] --clipping-range n,f
// The view-up written is one that makeScene turns back into the one the view matrix uses
// (Camera::transformUp()), now and then an ulp off it.
std::string cameraArgs(const Camera& camera);

// `word` as a POSIX shell reads it back: unchanged when it holds only characters no shell
// treats specially, else in single quotes.
std::string shellQuote(const std::string& word);

}  // namespace ptvr::scene
