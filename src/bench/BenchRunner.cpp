#include "bench/BenchRunner.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <ostream>

#include "bench/ConsoleTable.h"
#include "bench/ReferenceCache.h"
#include "core/Clock.h"
#include "core/Error.h"
#include "core/Hash.h"
#include "render/Counters.h"
#include "core/IsoSurface.h"
#include "core/OutOfMemory.h"
#include "image/ImageIO.h"
#include "io/Series.h"
#include "play/Player.h"
#include "scene/IsoOptionText.h"
#include "sort/Sorter.h"

namespace ptvr::bench {

namespace fs = std::filesystem;
std::unique_ptr<Renderer> BenchConfig::rendererFor(const BenchMode& mode) const {
  return makeRenderer ? makeRenderer(mode.renderer, mode.options)
                      : RendererRegistry::instance().create(mode.renderer, mode.options);
}

namespace {

std::string fileName(std::string mode) {
  for (auto& c : mode)
    if (c == '/' || c == '=' || c == ' ') c = '_';
  return mode;
}

// 16 hex digits of the float pixels' FNV-1a hash: equal images, equal hashes.
std::string imageHash(const ImageRGBA& image) {
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx",
                static_cast<unsigned long long>(fnv1a64(std::string_view(
                    reinterpret_cast<const char*>(image.pixels.data()),
                    image.pixels.size() * sizeof(float)))));
  return hash;
}

// The bench's own count of order violations for a sorter in this view (one sort).
double countViolations(const std::string& sorterName, const Scene& scene) {
  const auto v = countSorterViolations(sorterName, *scene.mesh, sortViewFrom(scene.camera));
  return v ? double(v->faces) : -1;  // -1: a GL sorter, not counted
}

// Runs `mode` for config.frames frames and compares the last with `reference`.
ModeResult runMode(const BenchMode& mode, const Scene& scene, const ImageRGBA& reference,
                   const BenchConfig& config, const std::string& imageDir, double orbit) {
  ModeResult r;
  r.mode = mode.name;
  r.renderer = mode.renderer;
  r.sorter = mode.options.sorter;
  r.params = mode.options.params;
  r.isReference = false;
  try {
    auto renderer = config.rendererFor(mode);
    const int frames = std::max(1, config.frames);
    std::vector<double> totals;
    std::map<std::string, std::vector<double>> phaseTimes;
    std::vector<std::string> phaseOrder;
    ImageRGBA last;
    // BenchScene::orbit: frame f shows the turned view when an odd number of frames
    // follow it, so the last frame has the scene's own view.
    Scene turned = scene;
    turned.camera.azimuth(orbit);
    for (int f = 0; f < frames; ++f) {
      FrameStats stats;
      const Scene& shown = orbit != 0 && (frames - 1 - f) % 2 == 1 ? turned : scene;
      const auto t0 = Clock::now();
      last = renderer->render(shown, stats);
      const double wall = secondsSince(t0);
      r.counters = stats.counters;
      r.notes = stats.notes;
      // With a single frame the warm-up is all there is: it is also the timed frame.
      const bool warmup = f == 0;
      if (warmup) {
        r.warmupSeconds = wall;
        r.warmupPhases = stats.phases;
      }
      if (!warmup || frames == 1) {
        totals.push_back(wall);
        for (const auto& [name, s] : stats.phases) {
          if (!phaseTimes.count(name)) phaseOrder.push_back(name);
          phaseTimes[name].push_back(s);
        }
      }
    }
    r.timedFrames = int(totals.size());
    r.total = summarize(totals);
    for (const auto& name : phaseOrder) r.phases.push_back({name, summarize(phaseTimes[name])});
    r.imageHash = imageHash(last);
    if (!config.timingOnly) {
      r.error = compareImages(last, reference);
      r.hasError = true;
    }
    if (!imageDir.empty() && config.writesFiles)
      writeImage(last, (fs::path(imageDir) / (fileName(mode.name) + ".png")).string());
  } catch (const std::exception& e) {
    r.status = e.what();
  }
  r.peakRssMiB = peakResidentMiB();
  return r;
}


// The reference of `scene`: from the cache, or rendered now and stored. Fills the
// scene's reference fields and returns the reference row.
ModeResult obtainReference(const ReferenceCache& cache, const ReferenceInputs& inputs,
                           const Scene& scene, const BenchConfig& config, const std::string& tag,
                           SceneResult& sr, ImageRGBA& reference, std::ostream& progress) {
  const std::string key = referenceKeyText(inputs, scene);
  sr.referenceHash = referenceHash(inputs, scene);
  sr.referencePath = cache.imagePath(sr.referenceHash);
  ModeResult refRow;
  refRow.mode = "reference";
  refRow.renderer = "reference";
  refRow.isReference = true;
  if (auto cached = cache.load(sr.referenceHash, key, scene.width, scene.height)) {
    reference = std::move(cached->image);
    sr.referenceSeconds = cached->seconds;
    sr.referenceCached = true;
    refRow.status = "cached";
    refRow.warmupSeconds = cached->seconds;
    progress << "bench: " << tag << " reference from " << sr.referencePath << "\n";
  } else {
    progress << "bench: " << tag << " rendering the reference (" << sr.cells << " tets, "
             << scene.width << "x" << scene.height << ")\n" << std::flush;
    RendererOptions ro = config.referenceOptions;
    auto ref = RendererRegistry::instance().create("reference", ro);
    FrameStats stats;
    const auto t0 = Clock::now();
    reference = ref->render(scene, stats);
    sr.referenceSeconds = secondsSince(t0);
    cache.store(sr.referenceHash, key, {reference, sr.referenceSeconds});
    refRow.timedFrames = 1;
    refRow.warmupSeconds = sr.referenceSeconds;
    refRow.warmupPhases = stats.phases;
    refRow.total = summarize(std::vector<double>{sr.referenceSeconds});
    for (const auto& [name, s] : stats.phases)
      refRow.phases.push_back({name, summarize(std::vector<double>{s})});
    refRow.counters = stats.counters;
    refRow.notes = stats.notes;
    refRow.hasError = true;
    refRow.error = compareImages(reference, reference);
  }
  refRow.peakRssMiB = peakResidentMiB();
  return refRow;
}

// Plays `series` in `mode` with `prefetch` steps decoded ahead; frames go to `frameDir`
// (when config.writesFiles). The static rate is measured when `staticFrames` > 0. The last
// frame is compared with `reference` (the image of step `referenceStep`) unless
// config.timingOnly.
ModeResult runPlayback(const BenchMode& mode, std::size_t prefetch, const Series& series,
                       const std::vector<std::size_t>& steps, const Scene& scene,
                       const ImageRGBA& reference, std::size_t referenceStep, int staticFrames,
                       const fs::path& frameDir, const BenchConfig& config) {
  ModeResult r;
  r.mode = mode.name + "/play/prefetch=" + std::to_string(prefetch);
  r.renderer = mode.renderer;
  r.sorter = mode.options.sorter;
  r.params = mode.options.params;
  try {
    auto renderer = config.rendererFor(mode);
    PlayerConfig pc;
    pc.prefetch = prefetch;
    pc.onError = OnError::Skip;
    pc.writerThread = true;  // as `ptvr play` does
    pc.agreeOnStep = config.agreeOnStep;
    Player player(series, *renderer, scene, pc);
    if (config.writesFiles) fs::create_directories(frameDir);
    std::mutex lastMutex;
    ImageRGBA last;
    bool haveLast = false;
    FrameSink sink = [&](const FrameRecord& f, const ImageRGBA& image) {
      if (f.step == referenceStep) {
        std::lock_guard lock(lastMutex);
        last = image;
        haveLast = true;
      }
      if (!config.writesFiles) return;
      char name[32];
      std::snprintf(name, sizeof name, "%04zu.png", f.step);
      writeImage(image, (frameDir / name).string());
    };
    const PlayReport rep = player.play(steps, sink);

    PlaybackResult p;
    p.prefetch = prefetch;
    p.steps = steps.size();
    p.rendered = rep.rendered();
    p.failed = rep.failed();
    p.topologyChanges = rep.topologyChanges;
    p.wallSeconds = rep.wallSeconds;
    p.steadyRate = rep.steadyRate();
    p.wallRate = rep.wallSeconds > 0 ? double(p.rendered) / rep.wallSeconds : 0;
    p.peakPrefetchMiB = double(rep.peakPrefetchBytes) / (1024.0 * 1024.0);

    std::vector<const FrameRecord*> rendered;
    for (const auto& f : rep.frames)
      if (f.rendered) rendered.push_back(&f);
    for (const auto& f : rep.frames)
      if (!f.error.empty()) r.notes.push_back("step " + std::to_string(f.step) + ": " + f.error);
    if (rendered.empty()) throw Error("no step of the series was rendered");
    const auto loop = [](const FrameRecord& f) { return f.t.ioWait + f.t.render; };
    const FrameRecord& first = *rendered.front();
    r.warmupSeconds = loop(first);
    // With a single frame the warm-up is all there is: it is also the timed frame.
    const std::size_t from = rendered.size() > 1 ? 1 : 0;
    static const char* const kPhases[] = {"io wait", "decode", "upload", "sort", "draw", "other", "write"};
    const auto phaseOf = [](const FrameTimes& t, int k) {
      const double v[] = {t.ioWait, t.decode, t.upload, t.sort, t.draw, t.other, t.write};
      return v[k];
    };
    for (int k = 0; k < 7; ++k) r.warmupPhases.push_back({kPhases[k], phaseOf(first.t, k)});
    std::vector<double> totals;
    std::vector<std::vector<double>> phaseTimes(7);
    for (std::size_t i = from; i < rendered.size(); ++i) {
      totals.push_back(loop(*rendered[i]));
      for (int k = 0; k < 7; ++k) phaseTimes[std::size_t(k)].push_back(phaseOf(rendered[i]->t, k));
    }
    r.timedFrames = int(totals.size());
    r.total = summarize(totals);
    for (int k = 0; k < 7; ++k) r.phases.push_back({kPhases[k], summarize(phaseTimes[std::size_t(k)])});
    const double n = double(totals.size());
    double* means[] = {&p.ioWait, &p.decode, &p.upload, &p.sort, &p.draw, &p.other, &p.write};
    for (int k = 0; k < 7; ++k) *means[k] = r.phases[std::size_t(k)].seconds.sum / n;
    p.frame = r.total.sum / n;
    if (rendered.back()->scalarBytes > 0)
      r.counters.push_back({counter::kScalarBytesUploaded, rendered.back()->scalarBytes});

    if (staticFrames > 0) {
      p.staticSeconds = player.staticFrameSeconds(staticFrames);
      p.staticRate = p.staticSeconds > 0 ? 1.0 / p.staticSeconds : 0;
    }
    if (config.timingOnly) {
      if (haveLast) r.imageHash = imageHash(last);
    } else if (haveLast) {
      r.error = compareImages(last, reference);
      r.hasError = true;
      r.imageHash = imageHash(last);
    } else {
      r.notes.push_back("step " + std::to_string(referenceStep) +
                        " (the reference's) was not rendered: no error");
    }
    r.playback = p;
  } catch (const std::exception& e) {
    r.status = e.what();
  }
  r.peakRssMiB = peakResidentMiB();
  return r;
}

// A scene with "series": the reference of the last step, then every mode played once
// per prefetch depth.
SceneResult runPlaybackScene(const BenchScene& bs, const std::vector<BenchMode>& modes,
                             const BenchConfig& config, const ReferenceCache& cache,
                             const std::string& tag, std::ostream& table, std::ostream& progress) {
  progress << "bench: " << tag << " opening the series " << bs.series << "\n" << std::flush;
  SeriesOptions so;
  so.read.format = bs.view.mesh.format;
  so.read.qFile = bs.view.mesh.qFile;
  so.read.sanitize = bs.view.mesh.sanitize;
  so.array = bs.view.mesh.array;
  std::optional<Series> opened;
  Scene scene;
  TetMesh lastMesh;
  std::size_t last = 0;
  try {
    opened.emplace(Series::open(bs.series, so));
    // The scene of the base step, as `ptvr play` makes it (its TF fitted to that step).
    scene::ViewOptions v = bs.view;
    v.mesh.array.clear();
    scene = scene::makeScene(opened->base(), v);
    last = opened->size() - 1;
    StepData d = opened->loadStep(last);
    if (d.mesh) {
      lastMesh = std::move(*d.mesh);
    } else {
      lastMesh = opened->base();
      lastMesh.arrays.at(0) = std::move(d.scalars);
    }
    lastMesh.arrays.at(0).revision = opened->base().arrays.at(0).revision + 1;
  } catch (const Error& e) {
    throw Error("bench: scene '" + bs.name + "': " + e.what());
  }
  const Series& series = *opened;
  for (const auto& n : series.notes()) progress << "bench: " << tag << " note: " << n << "\n";
  std::vector<std::size_t> steps(series.size());
  for (std::size_t k = 0; k < steps.size(); ++k) steps[k] = k;

  SceneResult sr;
  sr.name = bs.name;
  sr.mesh = series.step(last).path;
  sr.array = series.step(last).array;
  sr.cells = series.base().cellCount();
  sr.width = scene.width;
  sr.height = scene.height;
  sr.iso = formatIsoSurfaces(scene.isoSurfaces);
  sr.volume = scene.volume;
  sr.series = bs.series;
  sr.seriesSteps = series.size();
  sr.referenceStep = last;

  Scene refScene = scene;
  refScene.mesh = &lastMesh;
  refScene.array = 0;
  ReferenceInputs inputs;
  inputs.mesh = io::identifyFile(series.step(last).path, "bench");
  inputs.q = io::identifyFile(bs.view.mesh.qFile, "bench");
  inputs.format = bs.view.mesh.format;
  inputs.timeStep = 0;
  inputs.array = sr.array;
  ImageRGBA reference;
  std::optional<ModeResult> refRow;
  if (!config.timingOnly) refRow = obtainReference(cache, inputs, refScene, config, tag, sr, reference, progress);

  printSceneLine(table, sr, "series of " + std::to_string(series.size()) + " steps (" +
                                series.kindName() + "), reference = step " + std::to_string(last));
  printHeader(table);
  if (refRow) printRow(table, *refRow);
  printPlaybackHeader(table);
  table << std::flush;
  if (refRow) sr.modes.push_back(std::move(*refRow));

  const fs::path frames = fs::path(config.outDir) / "frames" / fileName(bs.name);
  std::size_t runIndex = 0;
  const std::size_t runs = modes.size() * bs.prefetch.size();
  for (const auto& mode : modes) {
    double staticSeconds = 0, staticRate = 0;
    bool measuredStatic = false;
    for (const std::size_t prefetch : bs.prefetch) {
      ++runIndex;
      progress << "bench: " << tag << " playback " << runIndex << "/" << runs << " " << mode.name
               << " prefetch " << prefetch << "\n" << std::flush;
      const std::string dir = fileName(mode.name) + "_prefetch" + std::to_string(prefetch);
      ModeResult r = runPlayback(mode, prefetch, series, steps, scene, reference, last,
                                 measuredStatic ? 0 : bs.staticFrames, frames / dir, config);
      if (r.playback) {
        if (!measuredStatic && r.playback->staticRate > 0) {
          staticSeconds = r.playback->staticSeconds;
          staticRate = r.playback->staticRate;
          measuredStatic = true;
        } else if (measuredStatic) {
          r.playback->staticSeconds = staticSeconds;  // one static measurement per mode
          r.playback->staticRate = staticRate;
        }
      }
      printPlaybackRow(table, r);
      table << std::flush;
      sr.modes.push_back(std::move(r));
    }
  }
  return sr;
}

}  // namespace

BenchReport runBench(const std::vector<BenchScene>& scenes, const std::vector<BenchMode>& allModes,
                     const BenchConfig& config, std::ostream& table, std::ostream& progress) {
  BenchReport report;
  report.frames = config.frames;
  const ReferenceCache cache((fs::path(config.outDir) / "cache").string());
  std::size_t sceneIndex = 0;
  for (const auto& bs : scenes) {
    ++sceneIndex;
    const std::string tag = "[" + std::to_string(sceneIndex) + "/" + std::to_string(scenes.size()) +
                            " " + bs.name + "]";
    const auto missing = missingFiles(bs);
    if (!missing.empty()) {
      std::string what = missing.front();
      for (std::size_t i = 1; i < missing.size(); ++i) what += ", " + missing[i];
      progress << "bench: warning: " << tag << " skipped: missing " << what << "\n";
      report.skipped.push_back(bs.name + ": missing " + what);
      continue;
    }
    std::vector<BenchMode> modes;
    // A scene's own `modes` narrows what it measures, except the default mode
    // (`--modes default`): what a plain render of every scene draws with.
    for (const auto& m : allModes)
      if (isDefaultMode(m.name) || matchesPattern(m.name, bs.modes)) modes.push_back(m);
    if (modes.empty() && !allModes.empty()) {
      progress << "bench: warning: " << tag << " skipped: no selected mode matches its modes '"
               << bs.modes << "'\n";
      report.skipped.push_back(bs.name + ": no selected mode matches '" + bs.modes + "'");
      continue;
    }
    if (bs.isPlayback()) {
      report.scenes.push_back(runPlaybackScene(bs, modes, config, cache, tag, table, progress));
      continue;
    }
    progress << "bench: " << tag << " loading " << bs.view.mesh.path << "\n" << std::flush;
    TetMesh mesh;
    Scene scene;
    try {
      mesh = scene::loadMesh(bs.view.mesh, scene::ArraysNeeded::Mapped);
      scene = scene::makeScene(mesh, bs.view);
    } catch (const Error& e) {
      throw Error("bench: scene '" + bs.name + "': " + e.what());
    }

    SceneResult sr;
    sr.name = bs.name;
    sr.mesh = bs.view.mesh.path;
    sr.array = mesh.arrays.empty() ? std::string() : mesh.arrays[scene.array].name;
    sr.cells = mesh.cellCount();
    sr.width = scene.width;
    sr.height = scene.height;
    sr.iso = formatIsoSurfaces(scene.isoSurfaces);
    sr.volume = scene.volume;

    ReferenceInputs inputs;
    inputs.mesh = io::identifyFile(bs.view.mesh.path, "bench");
    inputs.q = io::identifyFile(bs.view.mesh.qFile, "bench");
    inputs.format = bs.view.mesh.format;
    inputs.timeStep = bs.view.mesh.timeStep;
    inputs.array = sr.array;
    ImageRGBA reference;
    std::optional<ModeResult> refRow;
    if (!config.timingOnly)
      refRow = obtainReference(cache, inputs, scene, config, tag, sr, reference, progress);

    std::string imageDir;
    if (config.saveImages) {
      imageDir = (fs::path(config.outDir) / "images" / fileName(bs.name)).string();
      fs::create_directories(imageDir);
      if (refRow) writeImage(reference, (fs::path(imageDir) / "reference.png").string());
    }

    char orbitText[64] = "";
    if (bs.orbit != 0)
      std::snprintf(orbitText, sizeof orbitText, ", views alternating %g deg apart", bs.orbit);
    printSceneLine(table, sr, std::to_string(config.frames) + " frames per mode (first = warm-up)" +
                                  orbitText);
    printHeader(table);
    if (refRow) {
      printRow(table, *refRow);
      sr.modes.push_back(std::move(*refRow));
    }
    table << std::flush;

    std::map<std::string, double> violationsBySorter;
    std::map<std::string, std::string> modeByImage;
    std::size_t modeIndex = 0;
    for (const auto& mode : modes) {
      ++modeIndex;
      progress << "bench: " << tag << " mode " << modeIndex << "/" << modes.size() << " "
               << mode.name << "\n" << std::flush;
      BenchMode bricked = mode;  // the scene's bricks, over the command line's
      if (bs.view.rendererOptions.bricks.given() && mode.renderer != "reference")
        bricked.options.bricks = bs.view.rendererOptions.bricks;
      ModeResult r = runMode(bricked, scene, reference, config, imageDir, bs.orbit);
      if (mode.renderer == "reference") r.isReference = false;  // the check row
      if (!r.sorter.empty() && r.status == "ok" && !config.timingOnly) {
        auto it = violationsBySorter.find(r.sorter);
        if (it == violationsBySorter.end()) {
          double v = -1;
          try {
            v = countViolations(r.sorter, scene);
          } catch (const std::exception& e) {
            r.notes.push_back(std::string("bench: violation count failed: ") + e.what());
          }
          it = violationsBySorter.emplace(r.sorter, v).first;
        }
        r.benchViolations = it->second;
      }
      if (!r.imageHash.empty()) {
        const auto [it, isNew] = modeByImage.emplace(r.imageHash, r.mode);
        if (!isNew) {
          r.sameImageAs = it->second;
          progress << "bench: " << tag << " note: " << r.mode << " gave the same image as "
                   << it->second << "\n";
        }
      }
      printRow(table, r);
      table << std::flush;
      sr.modes.push_back(std::move(r));
    }
    report.scenes.push_back(std::move(sr));
  }
  return report;
}

}  // namespace ptvr::bench
