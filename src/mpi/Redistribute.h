#pragma once
// A .pvtu across ranks (issue #19): each rank reads only its share of the pieces (piece i
// on rank i mod N), the ranks agree on a k-d tree with one leaf per rank (each split at
// the cell-weighted quantile of the cells' centroids, from histograms summed over the
// ranks), every rank clips its cells at the planes exactly (bricks/PlaneSplit.h), and
// MPI_Alltoallv sends each leaf's cells to its rank, which welds what arrives into one
// mesh. The vertices are numbered in an order all ranks share (io/PvtuReader.h's
// readPiecesInOrder), so two ranks clipping cells that share a face make the same new
// vertices and the same quad diagonals, and the welded meshes conform.
#include <cstddef>
#include <string>

#include "bricks/BrickPartition.h"
#include "core/MeshSummary.h"
#include "core/TetMesh.h"
#include "io/MeshReader.h"
#include "mpi/MpiSession.h"

namespace ptvr::mpi {

// What one rank's redistribution did, for --stats: reading its pieces, clipping at the
// ranks' planes and the exchange; its cells as read and after clipping; what it sent to
// the other ranks.
struct RedistributionStats {
  double readSeconds = 0, clipSeconds = 0, exchangeSeconds = 0;
  double cellsRead = 0, cellsClipped = 0, cellsSent = 0, verticesSent = 0, bytesSent = 0;
  // Every field, for gathering them over the ranks.
  static constexpr double RedistributionStats::*kFields[] = {
      &RedistributionStats::readSeconds,  &RedistributionStats::clipSeconds, &RedistributionStats::exchangeSeconds,
      &RedistributionStats::cellsRead,    &RedistributionStats::cellsClipped, &RedistributionStats::cellsSent,
      &RedistributionStats::verticesSent, &RedistributionStats::bytesSent};
};

struct Redistributed {
  TetMesh mesh;                 // this rank's leaf of the tree
  bricks::BrickPartition ranks; // the tree over the ranks: brick r is rank r's box (no meshes)
  MeshSummary summary;          // the whole mesh: bounds, the cells read, arrays and ranges
  std::size_t piecesRead = 0;
  RedistributionStats stats;
};

// A collective; throws Error (on every rank alike) when a rank cannot read its pieces.
Redistributed redistributePvtu(const MpiSession& mpi, const std::string& path, const ReadOptions& options);

}  // namespace ptvr::mpi
