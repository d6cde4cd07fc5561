#include "reference/ReferenceRenderer.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>

#include <omp.h>
#include <unistd.h>

#include "core/Clock.h"
#include "core/Error.h"
#include "render/Counters.h"
#include "reference/TetRayCaster.h"

namespace ptvr {

namespace {

constexpr int kTile = 16;

// Percentage of tiles done on stderr: redrawn in place on a terminal (at most ~10 times a
// second), one line per 10% otherwise.
class Progress {
public:
  Progress(bool enabled, int total) : enabled_(enabled), tty_(isatty(2) != 0), total_(total) {}
  void tileDone() {
    if (!enabled_) return;
    const int done = ++done_;
    const int percent = done * 100 / total_;
    std::lock_guard lock(mutex_);
    if (tty_) {
      if (percent == lastPercent_ || (secondsSince(last_) < 0.1 && done != total_)) return;
      std::fprintf(stderr, "\rreference: %3d%% (%d/%d tiles)%s", percent, done, total_,
                   done == total_ ? "\n" : "");
    } else {
      if (percent / 10 == lastPercent_ / 10) return;
      std::fprintf(stderr, "reference: %d%% (%d/%d tiles)\n", percent, done, total_);
    }
    lastPercent_ = percent;
    last_ = Clock::now();
  }

private:
  bool enabled_, tty_;
  int total_;
  std::atomic<int> done_{0};
  std::mutex mutex_;
  int lastPercent_ = -1;
  Clock::time_point last_ = Clock::now();
};

}  // namespace

ImageRGBA ReferenceRenderer::render(const Scene& scene, FrameStats& stats) {
  if (!scene.mesh) throw Error("reference: the scene has no mesh");
  if (scene.width <= 0 || scene.height <= 0)
    throw Error("reference: image size " + std::to_string(scene.width) + "x" +
                std::to_string(scene.height) + " is empty");
  auto t0 = Clock::now();
  const reference::TetRayCaster caster(*scene.mesh, scene.array, scene.tf,
                                       {scene.isoSurfaces, scene.light, scene.volume});
  stats.addPhase("prepare", secondsSince(t0));

  t0 = Clock::now();
  ImageRGBA image(scene.width, scene.height);
  const int tilesX = (scene.width + kTile - 1) / kTile, tilesY = (scene.height + kTile - 1) / kTile;
  const int tiles = tilesX * tilesY;
  Progress progress(options_.progress, tiles);
  reference::TraceCounters total;
  // Rays in the mesh's local coordinates: the camera shifted by −origin in double, so a
  // mesh at 1e7 keeps the precision of its float offsets.
  Camera localCamera = scene.camera;
  localCamera.position -= scene.mesh->origin;
  localCamera.focalPoint -= scene.mesh->origin;
  const int threads = options_.threads > 0 ? options_.threads : omp_get_max_threads();
#pragma omp parallel num_threads(threads)
  {
    reference::TraceCounters counters;
#pragma omp for schedule(dynamic, 1)
    for (int tile = 0; tile < tiles; ++tile) {
      const int x0 = (tile % tilesX) * kTile, y0 = (tile / tilesX) * kTile;
      for (int y = y0; y < std::min(y0 + kTile, scene.height); ++y)
        for (int x = x0; x < std::min(x0 + kTile, scene.width); ++x) {
          const Ray ray = localCamera.pixelRay(x, y, scene.width, scene.height);
          const glm::dvec4 c = caster.traceLocal(ray, counters);
          float* p = image.at(x, y);
          for (int k = 0; k < 4; ++k) p[k] = static_cast<float>(c[k]);
        }
      progress.tileDone();
    }
#pragma omp critical(ptvr_reference_counters)
    total += counters;
  }
  stats.addPhase("trace", secondsSince(t0));
  stats.setCounter(counter::kRays, double(total.rays));
  stats.setCounter(counter::kCellSegments, double(total.segments));
  stats.setCounter(counter::kPieces, double(total.pieces));
  stats.setCounter(counter::kBoundaryEntries, double(total.entries));
  stats.setCounter(counter::kBoundaryReentries, double(total.reentries));
  stats.setCounter(counter::kWalkFallbacks, double(total.fallbacks));
  stats.setCounter(counter::kWalkStepLimits, double(total.stepLimits));
  stats.setCounter(counter::kSkippedEntries, double(total.skippedEntries));
  stats.setCounter(counter::kSkippedBoundaryFaces, double(caster.skippedBoundaryFaces()));
  stats.setCounter(counter::kIsoHits, double(total.isoHits));
  stats.setCounter(counter::kThreads, double(threads));
  if (total.stepLimits > 0 || total.skippedEntries > 0)
    stats.notes.push_back("reference: " + std::to_string(total.stepLimits) +
                          " walks hit the step limit and " + std::to_string(total.skippedEntries) +
                          " boundary entries were skipped (inconsistent or overlapping cells)");
  return image;
}

std::unique_ptr<Renderer> makeReferenceRenderer(const RendererOptions& options) {
  return std::make_unique<ReferenceRenderer>(options);
}

}  // namespace ptvr
