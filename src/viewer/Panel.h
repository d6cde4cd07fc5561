#pragma once
// The viewer's control panel (Dear ImGui, inside the window's frame): the series' time
// controls, the renderer with a combo for each parameter it declares, the transfer
// function, the background, the iso-surfaces and light, and what the last frame did.
//
// It changes the view through ViewState: the combos as requests the viewer runs through
// the same set() as a script's `set` (an error then shows in the panel instead of ending
// the session), the sliders and editors through the typed setters, whose changes it
// returns for the viewer to carry out. Time controls drive the SeriesPlayback directly.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "viewer/FrameInfo.h"
#include "viewer/FrameScheduler.h"
#include "viewer/SeriesPlayback.h"
#include "viewer/TfEditorPanel.h"
#include "viewer/ViewState.h"

namespace ptvr::viewer {

// What the user asked for in one frame of the panel.
struct PanelRequests {
  std::vector<std::pair<std::string, std::string>> sets;  // ViewState::set(key, value), in order
  Changes changes = kNoChange;                            // from the typed setters the panel called
  bool screenshot = false;                                // key `s`'s screenshot
  std::optional<double> interactiveScale;                 // a new FrameScheduler scale
  std::string error;                                      // an action of the panel's own failed
  bool interacting = false;                               // the editor drags a point
  // The editor's "load preset file": the file and the preset's Name (empty: the first).
  std::optional<std::pair<std::string, std::string>> loadTf;
};

class Panel {
public:
  // `isoOpen`: the iso-surface section starts open (the command line gave iso-surfaces).
  explicit Panel(bool isoOpen) : isoOpen_(isoOpen) {}

  // Draws the panel (between ImGui::NewFrame and ImGui::Render). `series` is null for one
  // mesh; `message` is the viewer's last message (an error, a topology change).
  PanelRequests draw(ViewState& state, SeriesPlayback* series, const FrameScheduler& frames,
                     const FrameInfo& frame, const std::string& message);
  void toggleHelp() { showHelp_ = !showHelp_; }

private:
  void drawRenderer(const ViewState& state, PanelRequests& out);
  void drawTransferFunction(ViewState& state, const FrameScheduler& frames, PanelRequests& out);
  void drawTime(ViewState& state, SeriesPlayback& series, PanelRequests& out);
  void drawIso(ViewState& state, PanelRequests& out);
  void drawFrame(const ViewState& state, const SeriesPlayback* series, const FrameScheduler& frames,
                 const FrameInfo& frame, PanelRequests& out);
  void countViolations(const ViewState& state);

  bool isoOpen_;
  bool showHelp_ = false;
  std::string violations_;  // the last "count visibility violations"
  TfEditorPanel tfEditor_;
};

}  // namespace ptvr::viewer
