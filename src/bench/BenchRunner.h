#pragma once
// `ptvr bench`: renders every scene in every mode, measures time per phase over N frames
// and the image error of the last frame against the exact reference (cached), and
// collects the results for Results.h. GL enters only through the renderers.
#include <iosfwd>
#include <map>
#include <optional>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bench/Modes.h"
#include "bench/SceneFile.h"
#include "bench/Statistics.h"
#include "image/ImageCompare.h"

namespace ptvr::bench {

struct BenchConfig {
  int frames = 3;  // per mode; the first is the warm-up (reported apart), the rest timed
  std::string outDir = "bench-out";  // cache/ and images/ go below it
  RendererOptions referenceOptions;  // threads for the reference
  bool saveImages = false;           // DIR/images/<scene>/<mode>.png of the last frame
  // Times only (`--timing-only`, tools/gpu-bench.sh): no reference is rendered or read,
  // so no error and no violation count; for meshes whose CPU reference would take hours.
  bool timingOnly = false;
  // Makes each mode's renderer (null: the registry). `mpirun -np N ptvr bench` gives one
  // that draws the mode across the ranks (mpi/RankRenderer.h): every rank then runs the
  // same modes in the same order, and plays the playback scenes' steps in step with the
  // others through agreeOnStep (play/Player.h's PlayerConfig::agreeOnStep).
  std::function<std::unique_ptr<Renderer>(const std::string& renderer, const RendererOptions&)> makeRenderer;
  std::function<std::string(const std::string& error)> agreeOnStep;
  // `mode`'s renderer: makeRenderer's, or the registry's without one.
  std::unique_ptr<Renderer> rendererFor(const BenchMode& mode) const;
  bool writesFiles = true;  // false on MPI ranks other than 0: no images, no cache
};

struct PhaseSummary {
  std::string name;
  Summary seconds;
};

// A playback row (a scene with "series", issue #8): the series played through
// play/Player.h with one prefetch depth. Means are over the rendered frames after the
// first (the first, with the renderer's set-up and the whole upload, is the warm-up), as
// is steadyRate; `frame` is the render loop's time per frame (io wait + render).
struct PlaybackResult {
  std::size_t prefetch = 0;
  std::size_t steps = 0, rendered = 0, failed = 0, topologyChanges = 0;
  double ioWait = 0, decode = 0, upload = 0, sort = 0, draw = 0, other = 0, write = 0, frame = 0;
  double wallSeconds = 0;  // play() from start to the last frame written
  double steadyRate = 0;   // frames/s after the first frame (PlayReport::steadyRate)
  double wallRate = 0;     // rendered frames / wallSeconds
  double staticSeconds = 0, staticRate = 0;  // Player::staticFrameSeconds (0: not measured)
  double peakPrefetchMiB = 0;
  double playbackOverStatic() const { return staticRate > 0 ? steadyRate / staticRate : 0; }
};

struct ModeResult {
  std::string mode, renderer, sorter;
  std::map<std::string, std::string> params;
  std::string status = "ok";  // "ok", "cached" (reference from cache) or the error text
  bool isReference = false;
  int timedFrames = 0;
  double warmupSeconds = 0;  // wall time of the first frame
  std::vector<std::pair<std::string, double>> warmupPhases;
  std::vector<PhaseSummary> phases;  // over the timed frames, in the order they ran
  Summary total;                     // wall time of render() per timed frame
  bool hasError = false;
  ImageDiff error;  // last frame against the reference
  std::vector<std::pair<std::string, double>> counters;  // of the last frame
  // Violations of the sorter's order for this view, counted by the bench itself
  // (countSorterViolations, one extra sort outside the timings), -1 when the mode has no
  // sorter or a GL one. The table's "viol." column, the CSV and the JSON all print this.
  double benchViolations = -1;
  double peakRssMiB = 0;  // process peak resident set after the mode ran
  // FNV-1a of the last frame's pixels, and the earlier mode of this scene whose last
  // frame was bit-identical ("" if none): shows parameters that change nothing.
  std::string imageHash, sameImageAs;
  std::vector<std::string> notes;
  std::optional<PlaybackResult> playback;  // only on playback rows
};

struct SceneResult {
  std::string name, mesh, array;
  std::string iso;  // formatIsoSurfaces of the scene ("" without), for the table
  bool volume = true;
  // Playback scenes: the series spec, its step count, and the step the reference shows
  // (the last; each playback row's last frame is compared with it).
  std::string series;
  std::size_t seriesSteps = 0, referenceStep = 0;
  std::size_t cells = 0;
  int width = 0, height = 0;
  std::string referenceHash, referencePath;
  double referenceSeconds = 0;
  bool referenceCached = false;
  std::vector<ModeResult> modes;  // modes[0] is the reference row (none: --timing-only)
};

struct BenchReport {
  std::string command;
  int frames = 0;
  std::vector<SceneResult> scenes;
  std::vector<std::string> skipped;  // "name: why"
};

// Renders the reference of `scene` (or loads it from DIR/cache), then every mode (those
// matching the scene's own "modes", when it has them). A playback scene instead plays its
// series in every mode once per prefetch depth (frames to DIR/frames/<scene>/<mode>/), and
// measures the static rate once per mode; the reference is that of the last step.
// Writes a table line per mode to `table` and progress lines to `progress`. A mode that
// throws is reported with its message as status; the bench goes on.
BenchReport runBench(const std::vector<BenchScene>& scenes, const std::vector<BenchMode>& modes,
                     const BenchConfig& config, std::ostream& table, std::ostream& progress);


}  // namespace ptvr::bench
