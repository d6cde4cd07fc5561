#pragma once
// `mpirun -np N ptvr render ...` (issue #19): every rank gets the same partition of the
// mesh into bricks (from one file, read and cut the same way by every rank, or from a
// brick cache: rank 0 writes it when needed, then every rank reads only its own bricks),
// draws the bricks of its subtree (mpi/RankRegions.h) into premultiplied float RGBA, and
// IceT composites the images in the ranks' front-to-back order; rank 0 has the image.
// Errors on any rank end every rank with the first one's message (naming its rank).
#include <string>
#include <vector>

#include "core/Image.h"
#include "mpi/IceTComposite.h"
#include "mpi/MpiSession.h"
#include "render/FrameStats.h"
#include "render/Scene.h"
#include "scene/ViewOptions.h"

namespace ptvr::mpi {

struct RankReport {
  double bricks = 0, cells = 0, renderSeconds = 0, loadSeconds = 0;
  // A .pvtu's redistribution (part of the load): reading the pieces, clipping at the
  // ranks' planes, the exchange; the cells read and after clipping, and what this rank
  // sent to the others (all 0 without one).
  bool redistributed = false;
  double readSeconds = 0, clipSeconds = 0, exchangeSeconds = 0;
  double cellsRead = 0, cellsClipped = 0, cellsSent = 0, verticesSent = 0, bytesSent = 0;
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
