#pragma once
// A scripted viewer session (`ptvr view --script FILE`), GL-free: one action per line,
// blank lines and lines starting with '#' ignored.
//   orbit DAZ DEL        turntable orbit, degrees (azimuth, elevation)
//   zoom F               Camera::zoom(F), F > 0
//   pan DX DY            move the scene by DX of the view's width, DY of its height
//   reset                the CLI's default camera (as key `r`)
//   set tf NAME          transfer-function preset (fitted to the current scalar range)
//   set sorter NAME      visibility sorter
//   set renderer NAME    renderer
//   set PARAM VALUE      a renderer parameter the registry declares (interp, integrate,
//                        cull for hapt): one of its declared values
//   set opacity F        opacity scale, F > 0
//   set iso V1[:COLOUR[:OPACITY]],…   replace the iso-surfaces (the --iso syntax); none clears
//   set light headlight|X,Y,Z[:A,D,S,N]   the iso-surfaces' light (the --light syntax)
//   set volume on|off    draw the volume, or the iso-surfaces alone
//   set loop on|off      a time series: wrap around at the last step (play, step keys)
//   set moving on|off    act as if the camera were being dragged (renders at the
//                        interactive scale) until off, which refines
//   step K               a time series: show step K (0-based); the script goes on once
//                        it is decoded and rendered
//   play N               a time series: advance N steps, rendering each (wraps around
//                        with loop on, else stops at the last step; no rate cap)
//   tf ACTION ...        edit the transfer function (TfEdit.h): tf add S A, tf move I S A,
//                        tf remove I, tf color S #rrggbb, tf color-move I S,
//                        tf color-remove I, tf space NAME, tf undo, tf redo, tf save FILE,
//                        tf load FILE (a file that cannot be read: a message, the session
//                        goes on with the previous function)
//   wait-frames N        draw N more frames before the next action
//   screenshot PATH      the renderer's full-resolution image (.png over the background, .exr)
//   window-shot PATH     the window's back buffer, panel included (.png)
//   camera-out           print the view as `ptvr render` options on stdout: the camera,
//                        --size and every option that differs from its default
//                        (scene/ViewArgs.h)
//   quit                 end the session
// Parse errors are Error("<file>:<line>: ..."); so are errors while running (an unknown
// sorter, a step beyond the series, a step that cannot be read: step and play stop the
// session there rather than skip it, unlike the panel and `ptvr play`). The `set` keys
// and what can be checked of their values without a view come from ViewKeys.h, so a
// script is checked against the renderers' declaration before the window opens.
#include <string>
#include <vector>

#include "viewer/TfEdit.h"
#include "viewer/ViewKeys.h"

namespace ptvr::viewer {

struct ScriptAction {
  enum class Kind {
    Orbit, Zoom, Pan, Reset, Set, WaitFrames, Screenshot, WindowShot, CameraOut, Quit, Step, Play, Tf
  };
  Kind kind = Kind::Quit;
  double a = 0, b = 0;   // orbit: az, el; zoom: factor; pan: dx, dy; wait-frames, play: N;
                         // step: K
  std::string key;       // set: one of scriptSetKeys(renderers)
  std::string text;      // set: value; screenshot / window-shot: path
  TfEdit tf;             // tf: the edit
  std::string where;     // "<file>:<line>", for messages about this action
};

// `source` names the text in messages (the file name); `renderers` declares the renderer
// parameters `set` takes (RendererRegistry::instance().entries()).
std::vector<ScriptAction> parseScript(const std::string& text, const std::string& source,
                                      const RendererEntries& renderers);
// Reads and parses a file; Error names the file when it cannot be read.
std::vector<ScriptAction> readScript(const std::string& path, const RendererEntries& renderers);

// The `set` keys parseScript accepts: setKeys(renderers).
std::vector<std::string> scriptSetKeys(const RendererEntries& renderers);

}  // namespace ptvr::viewer
