// Whether skipping runs of transparent cells would pay (issue #16), not a test: raycast
// steps through culled cells (a step, no integration); it could instead stop at a face
// into a culled cell and re-enter through Embree at the next visible one, if the entry
// scene held the faces between visible and culled cells. This prints how many there are
// under the "peak" preset (fitted to the array's range) and what Embree takes to build a
// scene of the mesh's boundary, whose rate prices the rebuild a transfer-function change
// would need.
//   build/release/tests/raycast/ptvr_empty_space_bench MESH Q-FILE|"" ARRAY
#include <algorithm>
#include <chrono>
#include <cstdio>
#include "culling/EmptySpaceCulling.h"
#include "io/TransferFunctionFile.h"
#include "raycast/BoundaryEntries.h"
#include "raycast/WalkMesh.h"
#include "scene/ViewOptions.h"

using namespace ptvr;
int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s MESH Q-FILE|\"\" ARRAY\n", argv[0]);
    return 2;
  }
  scene::MeshOptions mo; mo.path = argv[1]; mo.qFile = argv[2]; mo.array = argv[3];
  TetMesh mesh = scene::loadMesh(mo, scene::ArraysNeeded::Mapped);
  TransferFunction tf = loadTransferFunction("peak");
  const auto& vals = mesh.arrays[0].values;
  float lo = 1e30f, hi = -1e30f; for (float v : vals) lo = std::min(lo, v), hi = std::max(hi, v);
  tf.rescale(lo, hi);
  auto ranges = cellScalarRanges(mesh, vals);
  auto kept = visibleCells(tf, ranges, {}, true);
  std::vector<char> vis(mesh.cellCount(), 0); for (auto c : kept) vis[c] = 1;
  const auto& nb = mesh.neighbors();
  std::size_t interface = 0, boundaryVisible = 0;
  for (std::size_t c = 0; c < mesh.cellCount(); ++c) if (vis[c]) for (int f = 0; f < 4; ++f) {
    auto n = nb[c][f]; if (n == kBoundary) ++boundaryVisible; else if (!vis[std::size_t(n)]) ++interface; }
  auto w = raycast::WalkMesh::build(mesh, 0);
  auto t0 = std::chrono::steady_clock::now();
  raycast::BoundaryEntries e(w);
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("cells %zu visible %zu (%.1f%%); faces visible|culled %zu, visible on boundary %zu; mesh boundary triangles %zu, Embree build %.1f ms (%.2f M tri/s)\n",
    mesh.cellCount(), kept.size(), 100.0 * double(kept.size()) / double(mesh.cellCount()), interface, boundaryVisible,
    w.boundary.size(), s * 1e3, double(w.boundary.size()) / s / 1e6);
}
