#pragma once
// A Renderer for one MPI rank (issue #19), for front ends that render frame after frame
// (`mpirun -np N ptvr play`): every rank is given the whole mesh of the frame (each reads
// the step itself), cuts it into the same bricks (again when the geometry or an array's
// values change: a new time step), draws the k-d subtree it owns (mpi/RankRegions.h)
// with the bricked renderer, and IceT composites the ranks' images in visibility order.
// render() is a collective: every rank must call it for the same frames. Rank 0 gets the
// image; the other ranks a transparent one of the same size. An error on any rank is
// thrown on every rank (naming the first rank that had it).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bricks/BrickBudget.h"
#include "mpi/IceTComposite.h"
#include "mpi/MpiSession.h"
#include "mpi/RankRegions.h"
#include "render/BrickedRenderer.h"
#include "render/Renderer.h"

namespace ptvr::mpi {

class RankRenderer : public Renderer {
public:
  // `inner` draws the rank's bricks: a bricked renderer (RendererOptions::bricks given).
  // `budget` cuts each frame's mesh (given: the options'; none: a quarter of a rank's share).
  RankRenderer(const MpiSession& mpi, std::unique_ptr<Renderer> inner, bricks::BudgetOptions budget,
               const std::string& composite);
  std::string name() const override { return inner_->name(); }
  ImageRGBA render(const Scene& scene, FrameStats& stats) override;

private:
  void repartition(const TetMesh& mesh, FrameStats& stats);

  const MpiSession& mpi_;
  std::unique_ptr<Renderer> inner_;
  bricks::BudgetOptions budget_;
  IceTCompositor compositor_;
  BrickedRenderer::Source source_;  // what the partition was cut from
  std::shared_ptr<const bricks::BrickPartition> whole_;  // the tree over every rank's bricks (no meshes)
  std::shared_ptr<const bricks::BrickPartition> mine_;
  RankRegions regions_;
};

// The renderer `name` with `options`, drawn across the ranks: a RankRenderer around the
// bricked renderer (the bricks come with each frame's scene; `options.bricks`, when given,
// cuts each frame's mesh). What `play` and `bench` make under mpirun.
std::unique_ptr<Renderer> makeRankRenderer(const MpiSession& mpi, const std::string& name, RendererOptions options,
                                           const std::string& composite);

}  // namespace ptvr::mpi
