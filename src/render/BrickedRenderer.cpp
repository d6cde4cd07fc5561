#include "render/BrickedRenderer.h"

#include <algorithm>
#include <set>

#include "bricks/BrickPrefetch.h"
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

BrickedRenderer::Source BrickedRenderer::Source::of(const TetMesh& mesh) {
  Source source{mesh.id(), mesh.vertexCount(), mesh.cellCount(), {}};
  for (const PointArray& a : mesh.arrays) source.revisions.push_back(a.revision);
  return source;
}

void BrickedRenderer::repartition(const TetMesh& mesh, FrameStats& stats) {
  Source source = Source::of(mesh);
  if (partition_ && source == source_) return;
  const auto t0 = Clock::now();
  // The renderers of the old bricks go first: their meshes go with the old partition.
  activate(nullptr);
  partition_.reset();
  // The caller owns the mesh for the frame: a one-brick partition holds it without owning.
  std::shared_ptr<const TetMesh> shared(&mesh, [](const TetMesh*) {});
  partition_ = std::make_shared<const bricks::BrickPartition>(bricks::partitionMesh(shared, budget_, partitionOptions_));
  source_ = std::move(source);
  stats.addPhase("bricks", secondsSince(t0));
}

void BrickedRenderer::activate(std::shared_ptr<const bricks::BrickPartition> p) {
  if (p == active_) return;
  resident_.clear();
  residentMeshes_.clear();
  residentGpuBytes_.clear();
  active_ = std::move(p);
  if (!active_) return;
  residency_ = bricks::planResidency(*active_, budget_);
  resident_.resize(active_->bricks.size());
  residentMeshes_.resize(active_->bricks.size());
  residentGpuBytes_.assign(active_->bricks.size(), 0);
}

Renderer& BrickedRenderer::rendererFor(std::size_t brick) {
  if (!residency_.resident[brick]) {
    if (!streaming_) streaming_ = make_();
    return *streaming_;
  }
  if (!resident_[brick]) resident_[brick] = make_();
  return *resident_[brick];
}

// What one frame did, for its stats.
struct BrickedRenderer::Tally {
  std::size_t drawn = 0, hidden = 0, streamed = 0;
  double bytesStreamed = 0, bytesRead = 0, composite = 0, readSeconds = 0;
  double residentHost = 0, streamedHost = 0;  // bricks on disk: resident ones read, largest streamed one
  std::size_t toRead = 0;                     // streamed bricks read this frame
};

std::shared_ptr<const TetMesh> BrickedRenderer::brickMesh(std::size_t b, bricks::BrickPrefetch* prefetch,
                                                          std::size_t position, Tally& tally) {
  const bricks::BrickPartition& p = *active_;
  if (p.bricks[b].mesh) return p.bricks[b].mesh;  // held by the partition
  if (!residency_.resident[b]) {                  // streamed from disk: read ahead for this frame
    tally.bytesRead += double(p.store->bytes(b));
    return prefetch->take(position);
  }
  if (!residentMeshes_[b]) {  // resident: read once, then kept
    const auto t0 = Clock::now();
    residentMeshes_[b] = p.mesh(b);
    tally.readSeconds += secondsSince(t0);
    tally.bytesRead += double(p.store->bytes(b));
  }
  return residentMeshes_[b];
}

ImageRGBA BrickedRenderer::render(const Scene& scene, FrameStats& stats) {
  if (scene.bricks) {
    activate(scene.bricks);
  } else {
    if (!scene.mesh) throw Error("BrickedRenderer::render: the scene has no mesh and no bricks");
    repartition(*scene.mesh, stats);
    activate(partition_);
  }
  const bricks::BrickPartition& p = *active_;
  if (scene.mesh && p.bricks.size() == 1 && p.bricks[0].mesh.get() == scene.mesh) {
    // Not cut: the wrapped renderer on the mesh itself, and nothing else.
    ImageRGBA image = rendererFor(0).render(scene, stats);
    stats.setCounter(counter::kBricks, 1);
    return image;
  }

  ImageRGBA image(scene.width, scene.height);
  StatsMerge merge(stats);
  Tally tally;
  std::vector<std::size_t> order = p.backToFront(scene.camera);
  std::reverse(order.begin(), order.end());  // front to back: a hidden brick is never drawn
  std::vector<PixelRect> rects(p.bricks.size());
  for (std::size_t b : order) rects[b] = bricks::screenRect(p.bricks[b], scene.camera, scene.width, scene.height);
  // Bricks on disk that stream are read ahead, in drawing order, by a reader thread.
  std::vector<std::size_t> toRead, readPosition(p.bricks.size(), 0);
  if (p.store)
    for (std::size_t b : order)
      if (!residency_.resident[b] && !rects[b].empty()) {
        readPosition[b] = toRead.size();
        toRead.push_back(b);
      }
  tally.toRead = toRead.size();
  std::unique_ptr<bricks::BrickPrefetch> prefetch;
  if (!toRead.empty()) prefetch = std::make_unique<bricks::BrickPrefetch>(p, toRead);

  for (std::size_t b : order) {
    const PixelRect rect = rects[b];
    if (rect.empty()) continue;
    if (allOpaque(image, rect, kHiddenAlpha)) {
      ++tally.hidden;
      continue;
    }
    const std::shared_ptr<const TetMesh> mesh = brickMesh(b, prefetch.get(), readPosition[b], tally);
    Scene part = scene;
    part.mesh = mesh.get();
    part.bricks.reset();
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
      ++tally.streamed;
      tally.bytesStreamed += bricks::gpuBytes(p.bricks[b]);
      tally.streamedHost = std::max(tally.streamedHost, double(mesh->hostBytes()));
    }
    const auto t0 = Clock::now();
    compositeBehind(image, brickImage, rect);
    tally.composite += secondsSince(t0);
    ++tally.drawn;
  }
  if (prefetch) tally.readSeconds += prefetch->waitSeconds();
  report(tally, stats);
  return image;
}

void BrickedRenderer::report(const Tally& tally, FrameStats& stats) const {
  const bricks::BrickPartition& p = *active_;
  // Host bytes of the bricks: all of them when the partition holds them; else the resident
  // ones read so far and the streamed ones in flight at once (drawn and read ahead).
  double hostBytes = 0;
  if (p.store) {
    for (const auto& m : residentMeshes_)
      if (m) hostBytes += double(m->hostBytes());
    hostBytes += double(std::min<std::size_t>(tally.toRead, 2)) * tally.streamedHost;
    stats.addPhase("read wait", tally.readSeconds);
    stats.setCounter(counter::kBytesRead, tally.bytesRead);
  } else {
    for (const bricks::Brick& brick : p.bricks) hostBytes += double(brick.mesh->hostBytes());
  }
  stats.addPhase("composite", tally.composite);
  double gpuBytes = streamingGpuBytes_;
  for (double g : residentGpuBytes_) gpuBytes += g;
  stats.setCounter(counter::kGpuBytes, gpuBytes);
  stats.setCounter(counter::kBricks, double(p.bricks.size()));
  stats.setCounter(counter::kBricksDrawn, double(tally.drawn));
  stats.setCounter(counter::kBricksHidden, double(tally.hidden));
  stats.setCounter(counter::kBricksStreamed, double(tally.streamed));
  stats.setCounter(counter::kBytesStreamed, tally.bytesStreamed);
  stats.setCounter(counter::kBytesResident, residency_.residentBytes);
  stats.setCounter(counter::kCellsAddedByClipping, double(p.stats.cellsAdded()));
  stats.setCounter(counter::kBrickHostBytes, hostBytes);
  stats.notes.push_back("bricks: " + std::to_string(p.bricks.size()) + " (budget " + budget_.description + "), " +
                        std::to_string(p.bricks.size() - residency_.streamed) + " resident, " +
                        std::to_string(residency_.streamed) + " streamed");
}

}  // namespace ptvr
