#include "render/BrickedRenderer.h"

#include <algorithm>
#include <set>

#include "bricks/BrickScreen.h"
#include "core/Clock.h"
#include "core/Error.h"
#include "core/ImageComposite.h"
#include "render/Counters.h"

namespace ptvr {

namespace {

// Adds one brick's stats to the frame's (the rules are in BrickedRenderer.h).
class StatsMerge {
public:
  explicit StatsMerge(FrameStats& out) : out_(out) {}

  void add(const FrameStats& brick) {
    for (const auto& [name, seconds] : brick.phases) out_.addPhase(name, seconds);
    const double rays = brick.counter(counter::kRays, 0);
    for (const auto& [name, value] : brick.counters) {
      const double had = out_.counter(name, -1);
      if (name == counter::kStepsPerRay) {
        steps_ += value * rays;
        rays_ += rays;
        out_.setCounter(name, rays_ > 0 ? steps_ / rays_ : 0);
      } else if (name == counter::kThreads || name == counter::kIsoSurfaces || name == counter::kTfTablesPending) {
        out_.setCounter(name, std::max(had, value));
      } else if (name == counter::kSortSkipped) {
        out_.setCounter(name, had < 0 ? value : std::min(had, value));
      } else if (name != counter::kGpuBytes) {  // the renderer's total, set once at the end
        out_.setCounter(name, (had < 0 ? 0 : had) + value);
      }
    }
    for (const std::string& note : brick.notes)
      if (notes_.insert(note).second) out_.notes.push_back(note);
  }

private:
  FrameStats& out_;
  std::set<std::string> notes_;
  double steps_ = 0, rays_ = 0;
};

}  // namespace

BrickedRenderer::BrickedRenderer(std::string name, Make make, bricks::Budget budget,
                                 bricks::PartitionOptions partition)
    : name_(std::move(name)), make_(std::move(make)), budget_(std::move(budget)),
      partitionOptions_(partition) {}

BrickedRenderer::~BrickedRenderer() = default;

void BrickedRenderer::repartition(const TetMesh& mesh, FrameStats& stats) {
  Source source{mesh.id(), mesh.vertexCount(), mesh.cellCount(), {}};
  for (const PointArray& a : mesh.arrays) source.revisions.push_back(a.revision);
  if (partition_ && source == source_) return;
  const auto t0 = Clock::now();
  // The renderers of the old bricks go first: their meshes go with the old partition.
  resident_.clear();
  residentGpuBytes_.clear();
  partition_.reset();
  // The caller owns the mesh for the frame: a one-brick partition holds it without owning.
  std::shared_ptr<const TetMesh> shared(&mesh, [](const TetMesh*) {});
  partition_ = std::make_unique<bricks::BrickPartition>(bricks::partitionMesh(shared, budget_, partitionOptions_));
  residency_ = bricks::planResidency(*partition_, budget_);
  resident_.resize(partition_->bricks.size());
  residentGpuBytes_.assign(partition_->bricks.size(), 0);
  source_ = std::move(source);
  stats.addPhase("bricks", secondsSince(t0));
}

Renderer& BrickedRenderer::rendererFor(std::size_t brick) {
  if (!residency_.resident[brick]) {
    if (!streaming_) streaming_ = make_();
    return *streaming_;
  }
  if (!resident_[brick]) resident_[brick] = make_();
  return *resident_[brick];
}

ImageRGBA BrickedRenderer::render(const Scene& scene, FrameStats& stats) {
  if (!scene.mesh) throw Error("BrickedRenderer::render: the scene has no mesh");
  repartition(*scene.mesh, stats);
  const bricks::BrickPartition& p = *partition_;
  if (p.bricks.size() == 1 && p.bricks[0].mesh.get() == scene.mesh) {
    // Not cut: the wrapped renderer on the mesh itself, and nothing else.
    ImageRGBA image = rendererFor(0).render(scene, stats);
    stats.setCounter(counter::kBricks, 1);
    return image;
  }

  ImageRGBA image(scene.width, scene.height);
  StatsMerge merge(stats);
  std::size_t drawn = 0, hidden = 0, streamed = 0;
  double bytesStreamed = 0, composite = 0, hostBytes = 0;
  std::vector<std::size_t> order = p.backToFront(scene.camera);
  std::reverse(order.begin(), order.end());  // front to back: a hidden brick is never drawn
  for (std::size_t b : order) {
    const bricks::Brick& brick = p.bricks[b];
    hostBytes += double(brick.mesh->hostBytes());
    const PixelRect rect = bricks::screenRect(brick, scene.camera, scene.width, scene.height);
    if (rect.empty()) continue;
    if (allOpaque(image, rect, kHiddenAlpha)) {
      ++hidden;
      continue;
    }
    Scene part = scene;
    part.mesh = brick.mesh.get();
    part.front = &image;
    part.region = rect;
    FrameStats brickStats;
    const ImageRGBA brickImage = rendererFor(b).render(part, brickStats);
    merge.add(brickStats);
    const double gpu = std::max(0.0, brickStats.counter(counter::kGpuBytes, 0));
    if (residency_.resident[b]) {
      residentGpuBytes_[b] = gpu;
    } else {
      streamingGpuBytes_ = std::max(streamingGpuBytes_, gpu);
      ++streamed;
      bytesStreamed += bricks::gpuBytes(brick);
    }
    const auto t0 = Clock::now();
    compositeBehind(image, brickImage, rect);
    composite += secondsSince(t0);
    ++drawn;
  }
  stats.addPhase("composite", composite);
  double gpuBytes = streamingGpuBytes_;
  for (double g : residentGpuBytes_) gpuBytes += g;
  stats.setCounter(counter::kGpuBytes, gpuBytes);
  stats.setCounter(counter::kBricks, double(p.bricks.size()));
  stats.setCounter(counter::kBricksDrawn, double(drawn));
  stats.setCounter(counter::kBricksHidden, double(hidden));
  stats.setCounter(counter::kBricksStreamed, double(streamed));
  stats.setCounter(counter::kBytesStreamed, bytesStreamed);
  stats.setCounter(counter::kBytesResident, residency_.residentBytes);
  stats.setCounter(counter::kCellsAddedByClipping, double(p.stats.cellsAdded()));
  stats.setCounter(counter::kBrickHostBytes, hostBytes);
  stats.notes.push_back("bricks: " + std::to_string(p.bricks.size()) + " (budget " + budget_.description + "), " +
                        std::to_string(p.bricks.size() - residency_.streamed) + " resident, " +
                        std::to_string(residency_.streamed) + " streamed");
  return image;
}

}  // namespace ptvr
