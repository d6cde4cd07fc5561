#pragma once
// The panel's transfer-function editor (Dear ImGui): the opacity curve over the mapped
// array's histogram (linear or log), with its points, and the colour map as a bar
// underneath with its own points and a colour picker; the colour space, presets
// (shipped or any ParaView preset file), the range (from the data, the visible cells or
// by hand), undo and redo, and saving as a ParaView preset.
//
// Mouse: left click on the curve's canvas adds an opacity point, left drag moves one,
// right click (or Delete with it selected) removes it; the same on the colour bar for
// colour points (a click adds one in the colour the map has there). Every edit goes
// through ViewState (setTfNodes, one history step per drag), the same as a script's `tf`
// actions; a drag marks the frame as interacting, so the view renders at the
// interactive scale until it settles.
#include <optional>
#include <string>
#include <utility>

#include "viewer/Histogram.h"
#include "viewer/ViewState.h"

namespace ptvr::viewer {

// What the editor asked for in one frame, beyond its edits' changes.
struct TfEditorRequests {
  Changes changes = kNoChange;
  bool interacting = false;                    // a point is being dragged
  // "load preset file": the file and the preset's Name in it (empty: the first)
  std::optional<std::pair<std::string, std::string>> load;
  std::string message;                         // an edit or save failed, or what was saved
};

class TfEditorPanel {
public:
  TfEditorRequests draw(ViewState& state);

private:
  void drawCurve(ViewState& state, const TransferFunctionNodes& nodes, TfEditorRequests& out);
  void drawColorBar(ViewState& state, const TransferFunctionNodes& nodes, TfEditorRequests& out);
  void drawControls(ViewState& state, const TransferFunctionNodes& nodes, TfEditorRequests& out);

  Histogram histogram_;
  bool logScale_ = true;
  int opacityPoint_ = -1;   // selected opacity point
  int colorPoint_ = -1;     // selected colour point
  bool draggingOpacity_ = false, draggingColor_ = false;
  bool dragStarted_ = false;  // the drag has made its history step
  char path_[512] = "ptvr-tf.json";
  char loadPath_[512] = "";
  char loadName_[256] = "";
};

}  // namespace ptvr::viewer
