#include "mpi/RankRenderer.h"

#include <limits>

#include "bricks/BrickPartition.h"
#include "render/BrickedRenderer.h"
#include "core/Clock.h"
#include "core/Error.h"
#include "mpi/Together.h"

namespace ptvr::mpi {

RankRenderer::RankRenderer(const MpiSession& mpi, std::unique_ptr<Renderer> inner, bricks::BudgetOptions budget,
                           const std::string& composite)
    : mpi_(mpi), inner_(std::move(inner)), budget_(std::move(budget)), compositor_(composite) {}

void RankRenderer::repartition(const TetMesh& mesh, FrameStats& stats) {
  BrickedRenderer::Source source = BrickedRenderer::Source::of(mesh);
  if (whole_ && source == source_) return;
  const auto t0 = Clock::now();
  whole_.reset();
  mine_.reset();
  const bricks::BudgetOptions budget = budget_.given() ? budget_ : defaultBudget(mesh.cellCount(), mpi_.size());
  // The caller owns the mesh for the frame; the bricks are copies cut from it.
  std::shared_ptr<const TetMesh> shared(&mesh, [](const TetMesh*) {});
  whole_ = std::make_shared<const bricks::BrickPartition>(bricks::partitionMesh(shared, bricks::makeBudget(budget)));
  regions_ = assignRanks(*whole_, mpi_.size());
  mine_ = subPartition(*whole_, regions_, mpi_.rank());
  whole_ = treeOf(*whole_);  // the other ranks' bricks go; the tree stays for the order
  source_ = std::move(source);
  stats.addPhase("bricks", secondsSince(t0));
}

ImageRGBA RankRenderer::render(const Scene& scene, FrameStats& stats) {
  ImageRGBA image;
  together(mpi_, [&] {
    if (!scene.mesh) throw Error("RankRenderer: the scene has no mesh");
    repartition(*scene.mesh, stats);
    requireSamePartition(mpi_, *whole_);
  });
  together(mpi_, [&] {
    if (mine_->bricks.empty()) {
      image = ImageRGBA(scene.width, scene.height);
      return;
    }
    Scene part = scene;
    part.mesh = nullptr;
    part.bricks = mine_;
    image = inner_->render(part, stats);
  });
  CompositeStats composite;
  ImageRGBA out;
  together(mpi_, [&] { out = compositor_.composite(mpi_, image, rankOrder(*whole_, regions_, scene.camera), composite); });
  stats.addPhase("composite", composite.seconds);
  if (mpi_.rank() != 0) return ImageRGBA(scene.width, scene.height);
  return out;
}

std::unique_ptr<Renderer> makeRankRenderer(const MpiSession& mpi, const std::string& name, RendererOptions options,
                                           const std::string& composite) {
  const bricks::BudgetOptions budget = options.bricks;
  // The registry wraps a renderer in bricks only when a budget is given: the bricks come
  // with the scene here, so any budget will do.
  if (!options.bricks.given()) options.bricks.brickCells = std::numeric_limits<std::size_t>::max();
  return std::make_unique<RankRenderer>(mpi, RendererRegistry::instance().create(name, options), budget, composite);
}

}  // namespace ptvr::mpi
