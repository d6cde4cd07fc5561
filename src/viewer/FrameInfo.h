#pragma once
// What the last frames did, for the panel's "frame" section and `--stats`.
#include "render/FrameStats.h"

namespace ptvr::viewer {

struct FrameInfo {
  FrameStats stats;            // the renderer's phases and counters, last frame
  double renderSeconds = 0;    // the renderer's wall time
  double presentSeconds = 0;   // composite + texture upload
  double scale = 1.0;          // the last frame's image scale
  int rendered = 0, reduced = 0;  // frames rendered, of them at a reduced scale
  int windowFrames = 0;        // frames drawn to the window
};

}  // namespace ptvr::viewer
