#include "raycast/RaycastRenderer.h"

#include <algorithm>
#include <string>

#include <omp.h>

#include "core/Clock.h"
#include "core/Error.h"
#include "culling/EmptySpaceCulling.h"
#include "gl/DeviceProbe.h"
#include "raycast/BoundaryEntries.h"
#include "raycast/gl/GlWalk.h"
#include "raycast/PacketLanes.h"
#include "raycast/PacketWalk.h"
#include "raycast/RayWalk.h"
#include "raycast/WalkMesh.h"
#include "render/Counters.h"

namespace ptvr {

namespace {

constexpr int kTile = 16;

std::vector<float> sortedIsoValues(const Scene& scene) {
  std::vector<float> v;
  for (const auto& s : scene.isoSurfaces) v.push_back(float(s.value));
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

RaycastRenderer::RaycastRenderer(RaycastConfig config) : config_(config) {}
RaycastRenderer::~RaycastRenderer() = default;

void RaycastRenderer::prepare(const Scene& scene, FrameStats& stats) {
  const TetMesh& mesh = *scene.mesh;
  const auto t0 = Clock::now();
  if (!mesh_ || meshId_ != mesh.id() || array_ != scene.array) {
    entries_.reset();
    mesh_ = std::make_unique<raycast::WalkMesh>(raycast::WalkMesh::build(mesh, scene.array));
    entries_ = std::make_unique<raycast::BoundaryEntries>(*mesh_);
    meshId_ = mesh.id();
    array_ = scene.array;
    revision_ = mesh.arrays[scene.array].revision;
    cullValid_ = false;
    ++meshVersion_;
  } else if (revision_ != mesh.arrays[scene.array].revision) {
    mesh_->setScalars(mesh.arrays[scene.array].values);
    revision_ = mesh.arrays[scene.array].revision;
    cullValid_ = false;
    ++meshVersion_;
  }
  stats.addPhase("prepare", secondsSince(t0));
}

namespace {

// Scene::front where early termination needs it (max-opacity below 1), checked for size.
const ImageRGBA* frontOf(const Scene& scene, float maxOpacity) {
  const ImageRGBA* front = scene.front && maxOpacity < 1.f ? scene.front : nullptr;
  if (front && (front->width != scene.width || front->height != scene.height))
    throw Error("raycast: the image in front is " + std::to_string(front->width) + "x" +
                std::to_string(front->height) + ", the scene " + std::to_string(scene.width) + "x" +
                std::to_string(scene.height));
  return front;
}

// A ray behind opacity α_front stops when its own reaches (m − α_front) / (1 − α_front),
// where the whole ray's reaches m; one already there is not walked.
void startBehind(raycast::WalkRay& ray, float alphaFront, float m) {
  if (alphaFront >= m) {
    ray.tFar = ray.tNear;
    return;
  }
  ray.stopAlpha = (m - alphaFront) / (1.f - alphaFront);
}

}  // namespace

// Pixel (x, y)'s ray in the walk's space: the camera shifted by −origin in double, behind
// Scene::front where early termination needs it.
struct RayMaker {
  const raycast::RayWalk& walk;
  Camera localCamera;
  const ImageRGBA* front;
  float maxOpacity;
  int width, height;

  RayMaker(const raycast::RayWalk& w, const Scene& scene, float m)
      : walk(w), localCamera(scene.camera), front(frontOf(scene, m)), maxOpacity(m), width(scene.width),
        height(scene.height) {
    localCamera.position -= scene.mesh->origin;
    localCamera.focalPoint -= scene.mesh->origin;
  }
  raycast::WalkRay operator()(int x, int y) const {
    raycast::WalkRay ray = walk.toWalk(localCamera.pixelRay(x, y, width, height));
    if (front) startBehind(ray, front->at(x, y)[3], maxOpacity);
    return ray;
  }
};

void RaycastRenderer::cull(const Scene& scene, FrameStats& stats) {
  const auto t0 = Clock::now();
  const std::vector<float> iso = sortedIsoValues(scene);
  if (!cullValid_ || !sameOpacityCurve(cullTf_, scene.tf) || cullIso_ != iso ||
      cullVolume_ != scene.volume) {
    const TetMesh& mesh = *scene.mesh;
    const auto ranges = cellScalarRanges(mesh, mesh.arrays[scene.array].values);
    visible_.assign(mesh.cellCount(), 0);
    const auto kept = visibleCells(scene.tf, ranges, iso, scene.volume);
    for (const std::uint32_t c : kept) visible_[c] = 1;
    culled_ = mesh.cellCount() - kept.size();
    cullTf_ = scene.tf;
    cullIso_ = iso;
    cullVolume_ = scene.volume;
    cullValid_ = true;
    ++cullVersion_;
    const bool wasSkipping = visibleMesh_ != nullptr;
    visibleEntries_.reset();
    visibleMesh_.reset();
    if (config_.skipEmpty && culled_ > 0 && !kept.empty()) {
      visibleMesh_ = std::make_unique<raycast::WalkMesh>(mesh_->visiblePart(mesh, visible_));
      visibleEntries_ = std::make_unique<raycast::BoundaryEntries>(*visibleMesh_);
    }
    if (wasSkipping || visibleMesh_) ++meshVersion_;  // the mesh the walk reads changed
  }
  stats.addPhase("cull", secondsSince(t0));
}

void RaycastRenderer::report(const TetMesh& mesh, const raycast::WalkCounters& total, int threads,
                             const std::string& device, FrameStats& stats) const {
  stats.setCounter(counter::kTets, double(mesh.cellCount()));
  stats.setCounter(counter::kRays, double(total.rays));
  stats.setCounter(counter::kCellSegments, double(total.steps));
  stats.setCounter(counter::kStepsPerRay, total.rays ? double(total.steps) / double(total.rays) : 0.0);
  stats.setCounter(counter::kTransparentSteps, double(total.transparentSteps));
  stats.setCounter(counter::kBoundaryEntries, double(total.entries));
  stats.setCounter(counter::kBoundaryReentries, double(total.reentries));
  stats.setCounter(counter::kTerminatedRays, double(total.terminated));
  stats.setCounter(counter::kWalkFallbacks, double(total.fallbacks));
  stats.setCounter(counter::kWalkStepLimits, double(total.stepLimits));
  stats.setCounter(counter::kPieces, double(total.pieces));
  stats.setCounter(counter::kIsoHits, double(total.isoHits));
  stats.setCounter(counter::kCellsCulled, double(culled_));
  stats.setCounter(counter::kSkippedBoundaryFaces, double(mesh_->skippedBoundaryFaces));
  stats.setCounter(counter::kThreads, double(threads));
  stats.notes.push_back("raycast: " + device);
  if (total.stepLimits > 0)
    stats.notes.push_back("raycast: " + std::to_string(total.stepLimits) +
                          " walks hit the step limit (inconsistent or overlapping cells)");
}

std::string RaycastRenderer::chooseDevice(bool& gpu) const {
  switch (config_.device) {
    case RaycastDevice::Cpu: gpu = false; return "device cpu (--device cpu)";
    case RaycastDevice::Gpu: gpu = true; return "device gpu (--device gpu)";
    case RaycastDevice::Auto: break;
  }
  const GlDevice gl = probeGlDevice(config_.backend);
  gpu = !gl.software;
  if (gl.renderer.empty()) return "device cpu (--device auto: " + gl.words + ")";
  if (!gpu)
    return "device cpu (--device auto: " + gl.words +
           ", a software rasterizer, where the CPU walk measured 2.5-2.7x faster than the compute walk: "
           "bench/README.md, \"raycast\")";
  return "device gpu (--device auto: " + gl.words + ", a GPU)";
}

ImageRGBA RaycastRenderer::render(const Scene& scene, FrameStats& stats) {
  if (!scene.mesh) throw Error("raycast: the scene has no mesh");
  if (scene.width <= 0 || scene.height <= 0)
    throw Error("raycast: image size " + std::to_string(scene.width) + "x" +
                std::to_string(scene.height) + " is empty");
  if (scene.array >= scene.mesh->arrays.size())
    throw Error("raycast: no point array " + std::to_string(scene.array) + " (the mesh has " +
                std::to_string(scene.mesh->arrays.size()) + ")");
  prepare(scene, stats);
  cull(scene, stats);

  const TetMesh& mesh = *scene.mesh;
  const raycast::FloatTransfer tf(scene.tf);
  static const std::vector<glm::vec3> kNoGradients;
  const bool lit = !scene.isoSurfaces.empty() && scene.light.needsNormals();
  const std::vector<glm::vec3>& gradients = lit ? mesh.vertexGradients(scene.array) : kNoGradients;
  raycast::WalkSettings settings{scene.isoSurfaces, scene.light, scene.light.position - mesh.origin,
                                 scene.volume, config_.maxOpacity};
  // Skipping empty space, the walk sees only the visible cells (and enters them through
  // their own faces).
  const bool skipping = visibleMesh_ != nullptr;
  const raycast::RayWalk walk(skipping ? *visibleMesh_ : *mesh_, skipping ? *visibleEntries_ : *entries_, tf,
                              visible_, gradients, std::move(settings));
  const RayMaker rayAt(walk, scene, config_.maxOpacity);

  ImageRGBA image(scene.width, scene.height);
  // Only the pixels the scene asks for (a brick's: Scene::region); the rest stay empty.
  const PixelRect region = scene.region ? scene.region->clampedTo(scene.width, scene.height)
                                        : PixelRect::whole(scene.width, scene.height);
  bool gpu = false;
  std::string device = chooseDevice(gpu);
  const int threads = config_.threads > 0 ? config_.threads : omp_get_max_threads();
  raycast::WalkCounters total;
  if (gpu) {
    if (!gl_) gl_ = std::make_unique<raycast::GlWalk>(config_.backend, config_.debug);
    if (!region.empty())
      gl_->trace(walk, scene, gradients, meshVersion_, cullVersion_, [&rayAt](int x, int y) { return rayAt(x, y); },
                 threads, region, image, total, stats);
    device += ", " + gl_->description();
  } else {
    device += traceCpu(walk, rayAt, region, threads, image, total, stats);
  }
  if (skipping) device += ", empty space skipped (" + std::to_string(visibleMesh_->boundary.size()) + " faces of visible cells to enter by)";
  report(mesh, total, threads, device, stats);
  return image;
}

std::string RaycastRenderer::traceCpu(const raycast::RayWalk& walk, const RayMaker& rayAt, const PixelRect& region,
                                      int threads, ImageRGBA& image, raycast::WalkCounters& total,
                                      FrameStats& stats) const {
  const auto t0 = Clock::now();
  const int tilesX = (region.x1 - region.x0 + kTile - 1) / kTile;
  const int tilesY = (region.y1 - region.y0 + kTile - 1) / kTile;
  const int tiles = region.empty() ? 0 : tilesX * tilesY;
  const bool packets = config_.kernel != RaycastKernel::OneRay && !walk.hasSurfaces() &&
                       raycast::packetsFit(*mesh_);
  const raycast::PacketKernel kernel =
      config_.kernel == RaycastKernel::Avx2      ? raycast::PacketKernel::Avx2
      : config_.kernel == RaycastKernel::Sse2    ? raycast::PacketKernel::Sse2
      : config_.kernel == RaycastKernel::OmpSimd ? raycast::PacketKernel::OmpSimd
                                                 : raycast::PacketKernel::Best;
#pragma omp parallel num_threads(threads)
  {
    raycast::WalkCounters counters;
#pragma omp for schedule(dynamic, 1)
    for (int tile = 0; tile < tiles; ++tile) {
      const int x0 = region.x0 + (tile % tilesX) * kTile, y0 = region.y0 + (tile / tilesX) * kTile;
      const int x1 = std::min(x0 + kTile, region.x1), y1 = std::min(y0 + kTile, region.y1);
      raycast::WalkRay rays[kTile * kTile];
      glm::vec4 colours[kTile * kTile];
      std::size_t n = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) rays[n++] = rayAt(x, y);
      if (packets) {
        raycast::tracePacketed(walk, rays, n, colours, counters, kernel);
      } else {
        for (std::size_t i = 0; i < n; ++i) colours[i] = walk.trace(rays[i], counters);
      }
      n = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          float* p = image.at(x, y);
          for (int k = 0; k < 4; ++k) p[k] = colours[n][k];
          ++n;
        }
    }
#pragma omp critical(ptvr_raycast_counters)
    total += counters;
  }
  stats.addPhase("trace", secondsSince(t0));
  return packets ? std::string(", rays in SIMD packets of 8 (") +
                       (kernel == raycast::PacketKernel::OmpSimd                             ? "omp simd"
                        : kernel == raycast::PacketKernel::Sse2 || !raycast::avx2Available() ? "SSE2"
                                                                                              : "AVX2") +
                       ")"
                 : std::string(", one ray at a time");
}

}  // namespace ptvr
