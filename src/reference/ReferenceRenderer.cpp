#include "reference/ReferenceRenderer.h"

#include <algorithm>
#include <cstdint>

#include <omp.h>

#include "core/Clock.h"
#include "core/Error.h"
#include "core/ProgressMeter.h"
#include "render/Counters.h"
#include "reference/TetRayCaster.h"

namespace ptvr {

namespace {

constexpr int kTile = 16;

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
  ProgressMeter progress(options_.progress, "reference", std::uint64_t(tiles), "tiles");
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
      progress.advance();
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
