#pragma once
// What the viewer shows, GL-free: the Scene (mesh, array, camera, transfer function,
// iso-surfaces, light, volume, size), the parts of the transfer function the panel edits
// (preset or file, scalar range, opacity scale), the renderer by name with its options,
// the background, and the two switches a script sets (loop, moving).
//
// The panel and the script runner change it through the same setters, which validate
// (an Error names the key and lists what is valid) and say what changed, so that the
// viewer does only that: re-render, re-create the renderer, re-composite, or re-aim the
// series' prefetching. set(key, value) takes every `set` key; the typed setters are what
// set() calls after parsing, for the panel's sliders and editors.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/Camera.h"
#include "core/IsoSurface.h"
#include "core/TransferFunction.h"
#include "core/TransferFunctionNodes.h"
#include "render/Renderer.h"
#include "render/Scene.h"
#include "scene/ViewArgs.h"
#include "viewer/TfEdit.h"
#include "viewer/ViewKeys.h"

namespace ptvr::viewer {

// What a change asks of the viewer, as bits.
enum Change : unsigned {
  kNoChange = 0,
  kImage = 1u << 0,      // render again
  kRenderer = 1u << 1,   // create the renderer again (then render)
  kComposite = 1u << 2,  // composite the last image over the background again; no render
  kLoop = 1u << 3,       // the series' looping changed: what to prefetch
  kMoving = 1u << 4,     // the scheduler's "interacting" flag follows moving()
};
using Changes = unsigned;

// What the view may be set to: the renderers with what they declare (RendererRegistry's
// entries: sorter use, params) and the sorter names. Passed in so that tests can declare
// their own and the view needs no GL library for the sorter list.
struct ViewChoices {
  const RendererEntries* renderers = nullptr;
  std::vector<std::string> sorters;
};

// The view a session starts from.
struct ViewStart {
  Scene scene;             // makeScene() with the command line's options
  Camera defaultCamera;    // reset(): makeScene()'s camera without the camera options
  std::string tfName = "default";
  // The nodes scene.tf was built from, in their own units; absent: read from tfName.
  std::optional<TransferFunctionNodes> tfNodes;
  std::string renderer;
  RendererOptions rendererOptions;
  glm::vec3 background{0.0f};
  bool arrayGiven = false;  // --array was given (scene::ViewArgs::arrayGiven)
};

class ViewState {
public:
  ViewState(const ViewStart& start, ViewChoices choices);

  // `set KEY VALUE` of a script, and the panel's combos: any of setKeys(), checked by
  // checkSet() and then by the setter below. An unknown key or value is an Error that
  // names the key and lists the valid ones; nothing is dropped.
  Changes set(const std::string& key, const std::string& value);

  // The typed setters; each validates (Error) and returns what changed.
  Changes setTf(const std::string& nameOrFile);
  // A preset file; `presetName` picks one from a list file by its Name (empty: the first,
  // as setTf). Error names the file (and the names it holds); nothing changes then.
  Changes loadTf(const std::string& path, const std::string& presetName);
  Changes setOpacityScale(double scale);            // > 0: multiplies every attenuation
  Changes setRange(double lo, double hi);           // the transfer function's scalar range
  // The range of the mapped array over the mesh's vertices inside the view (its whole
  // range when none is inside).
  Changes setRangeToVisible();
  Changes setArray(std::size_t index);              // and fits the range to it
  Changes setRenderer(const std::string& name);
  Changes setSorter(const std::string& name);
  // A declared renderer parameter: one of the current renderer's values when it declares
  // the key, else one of another renderer's (kept for when that one is chosen).
  Changes setParam(const std::string& key, const std::string& value);
  Changes setIsoSurfaces(std::vector<IsoSurface> surfaces);
  Changes setLight(const Light& light);
  Changes setVolume(bool on);
  Changes setBackground(glm::vec3 rgb);
  Changes setLoop(bool on);
  Changes setMoving(bool on);

  // --- the transfer-function editor (TfEdit.h) ---------------------------------------
  // A script's `tf ...` action: node edits in data units, undo, redo, save. Each edit is
  // one step of the history; an edit the nodes cannot build (Error) changes nothing.
  Changes editTf(const TfEdit& edit);
  // The panel's: the nodes in data units as tfNodes() gives them, edited. `continues`: a
  // drag's later frames, which stay one step of the history with its first.
  Changes setTfNodes(TransferFunctionNodes nodes, bool continues = false);
  Changes undoTf();
  Changes redoTf();
  // Writes tfNodes() as a ParaView preset; from then on the view's --tf is that file.
  Changes saveTf(const std::string& path);
  // The nodes as the view shows them: mapped onto the scalar range, in data units.
  TransferFunctionNodes tfNodes() const;
  // The function was edited (or undone) since it was loaded or saved: --tf names no file
  // that holds it.
  bool tfEdited() const { return tfEdited_; }
  bool canUndoTf() const { return !undo_.empty(); }
  bool canRedoTf() const { return !redo_.empty(); }

  // Camera moves (CameraControl.h), each refitting the clipping range to the mesh.
  Changes orbit(double azimuthDegrees, double elevationDegrees);
  Changes pan(double dx, double dy);
  Changes zoom(double factor);
  Changes resetCamera();  // the default camera (key `r`, a script's `reset`)
  // The window's framebuffer size; the image is rendered at it.
  Changes setSize(int width, int height);
  // A series step on screen (its mesh, or a new one after a topology change, when the
  // bounds may differ too).
  Changes showMesh(const TetMesh& mesh, bool topologyChanged);

  const Scene& scene() const { return scene_; }
  const std::string& tfName() const { return tfName_; }
  double opacityScale() const { return opacityScale_; }
  double rangeLo() const { return rangeLo_; }
  double rangeHi() const { return rangeHi_; }
  glm::vec3 background() const { return background_; }
  bool loop() const { return loop_; }
  bool moving() const { return moving_; }
  const std::string& renderer() const { return renderer_; }
  const RendererOptions& rendererOptions() const { return rendererOptions_; }
  const RendererRegistry::Entry* rendererEntry() const;  // null: not a registered name
  const ViewChoices& choices() const { return choices_; }
  // The sorter the renderer draws with (its default when none was set); empty when the
  // renderer takes no sorter.
  std::string sorter() const;
  // The value of a parameter the renderer declares (its default when none was set);
  // Error when the renderer does not declare `key`.
  std::string param(const std::string& key) const;
  // The options to create the renderer with: only the params it declares (the others were
  // set for another renderer, which they stay for), no sorter when it takes none.
  RendererOptions rendererOptionsToCreate() const;
  // The view as `ptvr render` options (scene/ViewArgs.h); `series`: see ViewArgs::series.
  scene::ViewArgs viewArgs(bool series) const;

private:
  // What one step of the editor's history restores.
  struct TfSnapshot {
    TransferFunctionNodes nodes;
    double lo, hi;
  };
  TfSnapshot snapshot() const { return {nodes_, rangeLo_, rangeHi_}; }
  void restore(const TfSnapshot& s);
  // Nodes in data units become the function: built first (an Error changes nothing).
  Changes commitTf(TransferFunctionNodes dataNodes);
  // Loaded nodes in their own units become the function, one history step.
  Changes adoptTf(TransferFunctionNodes nodes, const std::string& tfName, bool edited);
  Changes applyTf();
  Changes cameraChanged();

  Scene scene_;
  Camera defaultCamera_;
  std::string tfName_;
  TransferFunctionNodes nodes_;  // as loaded or edited, in their own units
  TransferFunction baseTf_;      // nodes_.build(); scene_.tf is it rescaled and scaled
  std::vector<TfSnapshot> undo_, redo_;
  bool tfEdited_ = false;
  double unitDistance_;
  double rangeLo_, rangeHi_;
  double opacityScale_ = 1.0;
  glm::vec3 background_;
  std::string renderer_;
  RendererOptions rendererOptions_;
  bool arrayGiven_;
  bool loop_ = true, moving_ = false;
  ViewChoices choices_;
};

}  // namespace ptvr::viewer
