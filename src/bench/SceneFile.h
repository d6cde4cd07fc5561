#pragma once
// The scenes `ptvr bench` renders, read from a JSON file:
//
//   { "defaults": { "size": [256, 256] },           // optional; any scene key
//     "scenes": [
//       { "name": "post", "mesh": "../meshes/post.vtk", "array": "Pressure",
//         "tf": "default", "azimuth": 30, "elevation": 20 },
//       { "name": "bluntfin", "mesh": "${shared}/bluntfin/bluntfinxyz.bin",
//         "q": "${shared}/bluntfin/bluntfinq.bin", "array": "Density" } ] }
//
// A bare list of scenes is accepted too. Scene keys, with the CLI option each fills
// (scene::ViewOptions, turned into a Scene by scene::makeScene like `ptvr render` does):
//   name (required, unique), mesh (required), q, format, array, time_step,
//   tf, scalar_range [lo,hi], unit_distance, size [w,h],
//   azimuth, elevation, zoom, parallel, parallel_scale, camera_position [x,y,z],
//   focal_point [x,y,z], view_up [x,y,z], view_angle, clipping_range [near,far],
//   iso (--iso: the CLI text "v1[:colour[:opacity]],..." or a list of numbers and
//        {"value", "color" (name, #rrggbb or [r,g,b] in 0..1), "opacity"} objects),
//   light (--light: "headlight", "x,y,z[:a,d,s,n]", [x,y,z], or {"position": "headlight"
//        or [x,y,z], "material": [ambient, diffuse, specular, shininess] or an object
//        with those keys}), volume (--volume: true, or false for the iso-surfaces alone),
//   brick_cells (--brick-cells N), gpu_memory (--gpu-memory SIZE, e.g. "256M"): every mode
//        of the scene draws in bricks (render/BrickedRenderer.h), over bench's own options.
// Bench-only keys:
//   modes: comma-separated globs; this scene runs only the selected modes that match
//          (and the default mode, bench/Modes.h, when selected);
//   series (instead of mesh): a time series, anything io/Series.h Series::open accepts
//        (a .pvd, a printf pattern run_%04d.vtu, a numbered file, or one file with
//        "array" a glob over its arrays). The scene is then a playback scenario: every
//        mode plays the series through play/Player.h once per prefetch depth;
//   prefetch (series only): a depth or a list of depths, default [0, 2];
//   static_frames (series only): frames for the static rate (Player::staticFrameSeconds), default 3;
//   orbit (mesh only): degrees of azimuth; the frames alternate between the scene's view and
//        that view turned by `orbit`, ending on the scene's own (the one compared with the
//        reference), so every frame sees a new view and sorts again, as while the user
//        drags (the clipping range stays the scene's; VTK's reset leaves a wide margin,
//        so keep the angle small). Default 0: every frame has the same view and reuses
//        the last order.
// Paths (mesh, series, q, and tf when it is not a shipped preset) are relative to the
// scene file's folder; "${shared}" expands to the shared meshes folder. An unknown key, a
// wrong type or a missing required key is an Error naming the file, the scene and the key.
#include <string>
#include <vector>

#include "scene/ViewOptions.h"

namespace ptvr::bench {

struct BenchScene {
  std::string name;
  scene::ViewOptions view;  // mesh paths resolved; renderer fields unused
  std::string modes;      // globs over mode names; "" = every selected mode
  // Playback scenario (issue #8): the series spec (view.mesh.path is then empty;
  // view.mesh.qFile, format and array are the series' options).
  std::string series;
  std::vector<std::size_t> prefetch{0, 2};
  int staticFrames = 3;
  double orbit = 0;  // degrees of azimuth between consecutive frames (static scenes)
  bool isPlayback() const { return !series.empty(); }
};

// Parses scene-file text; `source` names it in messages, `baseDir` resolves relative
// paths, `sharedDir` replaces "${shared}".
std::vector<BenchScene> parseSceneFileText(const std::string& text, const std::string& source,
                                           const std::string& baseDir,
                                           const std::string& sharedDir);
std::vector<BenchScene> readSceneFile(const std::string& path, const std::string& sharedDir);

// The files a scene needs that do not exist (mesh, q; for a series its file, or the
// folder of a pattern), for "skipped" warnings.
std::vector<std::string> missingFiles(const BenchScene& scene);

}  // namespace ptvr::bench
