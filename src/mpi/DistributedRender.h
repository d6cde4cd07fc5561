#pragma once
// `mpirun -np N ptvr render ...` (issue #19): every rank gets the same partition of the
// mesh into bricks (from one file, read and cut the same way by every rank, or from a
// brick cache: rank 0 writes it when needed, then every rank reads only its own bricks),
// draws the bricks of its subtree (mpi/RankRegions.h) into premultiplied float RGBA, and
// IceT composites the images in the ranks' front-to-back order; rank 0 has the image.
// Errors on any rank end every rank with the first one's message (naming its rank).
#include <optional>
#include <string>
#include <vector>

#include "core/Image.h"
#include "mpi/IceTComposite.h"
#include "mpi/MpiSession.h"
#include "mpi/Redistribute.h"
#include "render/FrameStats.h"
#include "render/Scene.h"
#include "scene/ViewOptions.h"

namespace ptvr::mpi {

struct RankReport {
  double bricks = 0, cells = 0, renderSeconds = 0, loadSeconds = 0;
  // A .pvtu's redistribution (part of the load); absent without one.
  std::optional<RedistributionStats> redistribution;
};

struct DistributedFrame {
  ImageRGBA image;  // rank 0's: the composite; other ranks: empty
  Scene scene;
  std::string renderer;
  FrameStats stats;                 // this rank's
  std::vector<RankReport> ranks;    // on rank 0: every rank's
  CompositeStats composite;         // this rank's
  std::size_t cells = 0;            // the whole mesh's
  std::string array;
};

// Throws Error (the same on every rank) when any rank fails.
DistributedFrame renderDistributed(const MpiSession& mpi, const scene::ViewOptions& view, const std::string& cacheDir,
                                   const std::string& composite, bool progress);

}  // namespace ptvr::mpi
