#include "mpi/Redistribute.h"

#include <mpi.h>

#include <algorithm>
#include <cstring>
#include <limits>

#include "bricks/PlaneSplit.h"
#include "core/Clock.h"
#include "core/Error.h"
#include "io/InputChecks.h"
#include "io/PvtuReader.h"
#include "mpi/Together.h"

namespace ptvr::mpi {

namespace {

// The k-d tree over ranks [first, last): every rank runs it on its own fragment, in the
// same order, so the collectives pair up.
struct RankTree {
  const MpiSession& mpi;
  bricks::BrickPartition& tree;
  std::vector<TetMesh>& leaves;  // per rank: this rank's cells for that rank's box

  void split(int node, int first, int last, glm::vec3 lo, glm::vec3 hi, TetMesh fragment) {
    if (last - first == 1) {
      tree.nodes[std::size_t(node)].brick = first;
      tree.bricks[std::size_t(first)].lo = tree.origin + glm::dvec3(lo);
      tree.bricks[std::size_t(first)].hi = tree.origin + glm::dvec3(hi);
      leaves[std::size_t(first)] = std::move(fragment);
      return;
    }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
    // Histogram of the cell centroids along the axis, summed over the ranks.
    constexpr int kBins = 4096;
    std::vector<unsigned long long> counts(kBins, 0), total(kBins, 0);
    const double width = double(hi[axis] - lo[axis]) / kBins;
    for (const Tet& t : fragment.tets) {
      double c = 0;
      for (auto v : t) c += fragment.positions[v][axis];
      const int bin = width > 0 ? std::clamp(int((c / 4 - lo[axis]) / width), 0, kBins - 1) : 0;
      ++counts[std::size_t(bin)];
    }
    MPI_Allreduce(counts.data(), total.data(), kBins, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    unsigned long long all = 0;
    for (auto n : total) all += n;
    const int below = (last - first) / 2;
    const double want = double(all) * below / (last - first);
    int edge = kBins / 2;
    unsigned long long sum = 0;
    for (int b = 0; b < kBins; ++b) {
      sum += total[std::size_t(b)];
      if (double(sum) >= want) {
        edge = b + 1;
        break;
      }
    }
    // A plane where no rank snaps a vertex: the ranks' fragments share faces but not all
    // the cells around them, and could decide a snap differently (bricks/PlaneSplit.h).
    const bricks::AxisPlane plane = bricks::planeClearOfSnaps(
        {axis, float(double(lo[axis]) + width * edge)}, float(width), lo[axis], hi[axis],
        [&](const bricks::AxisPlane& p) {
          unsigned long long mine = bricks::snappedAt(fragment, p, true), all = 0;
          MPI_Allreduce(&mine, &all, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
          return all;
        });
    const float value = plane.value;
    bricks::SplitResult cut = bricks::splitAtPlane(fragment, plane, true);
    fragment = TetMesh();
    bricks::KdNode& n = tree.nodes[std::size_t(node)];
    n.axis = axis;
    n.split = value;
    const int c0 = int(tree.nodes.size()), c1 = c0 + 1;
    tree.nodes.emplace_back();
    tree.nodes.emplace_back();
    tree.nodes[std::size_t(node)].child[0] = c0;
    tree.nodes[std::size_t(node)].child[1] = c1;
    glm::vec3 midHi = hi, midLo = lo;
    midHi[axis] = value;
    midLo[axis] = value;
    split(c0, first, first + below, lo, midHi, std::move(cut.below));
    split(c1, first + below, last, midLo, hi, std::move(cut.above));
  }
};

// A fragment as bytes: counts, positions, cells, arrays.
std::vector<char> pack(const TetMesh& m) {
  const std::uint64_t head[3] = {m.vertexCount(), m.cellCount(), m.arrays.size()};
  std::vector<char> out(sizeof head + m.vertexCount() * sizeof(glm::vec3) + m.cellCount() * sizeof(Tet) +
                        m.arrays.size() * m.vertexCount() * sizeof(float));
  char* p = out.data();
  const auto put = [&p](const void* data, std::size_t bytes) {
    if (bytes) std::memcpy(p, data, bytes);
    p += bytes;
  };
  put(head, sizeof head);
  put(m.positions.data(), m.vertexCount() * sizeof(glm::vec3));
  put(m.tets.data(), m.cellCount() * sizeof(Tet));
  for (const PointArray& a : m.arrays) put(a.values.data(), a.values.size() * sizeof(float));
  return out;
}

// Appends a packed fragment to `into` (which has the arrays, by name).
void unpackInto(const char* p, TetMesh& into) {
  std::uint64_t head[3];
  std::memcpy(head, p, sizeof head);
  p += sizeof head;
  if (head[2] != into.arrays.size()) throw Error("redistribute: a fragment with " + std::to_string(head[2]) + " arrays");
  const auto base = std::uint32_t(into.positions.size());
  const std::size_t nv = head[0], nc = head[1];
  into.positions.resize(base + nv);
  std::memcpy(into.positions.data() + base, p, nv * sizeof(glm::vec3));
  p += nv * sizeof(glm::vec3);
  const std::size_t firstCell = into.tets.size();
  into.tets.resize(firstCell + nc);
  std::memcpy(into.tets.data() + firstCell, p, nc * sizeof(Tet));
  p += nc * sizeof(Tet);
  for (std::size_t c = firstCell; c < into.tets.size(); ++c)
    for (auto& v : into.tets[c]) v += base;
  for (PointArray& a : into.arrays) {
    a.values.resize(base + nv);
    std::memcpy(a.values.data() + base, p, nv * sizeof(float));
    p += nv * sizeof(float);
  }
}

// Sends each rank its leaf's cells (MPI_Alltoallv) and welds what arrives into one mesh;
// `out` gets what this rank sent to the others (bytes, cells, vertices).
TetMesh exchange(const MpiSession& mpi, std::vector<TetMesh>& leaves, const glm::dvec3& origin,
                 const std::vector<std::string>& names, const std::string& path, RedistributionStats& out) {
  const int n = mpi.size();
  const auto un = static_cast<std::size_t>(n);
  std::vector<std::vector<char>> packed(un);
  std::vector<long long> sendCounts(un), recvCounts(un);
  for (int r = 0; r < n; ++r) {
    if (r != mpi.rank()) {
      out.cellsSent += double(leaves[std::size_t(r)].cellCount());
      out.verticesSent += double(leaves[std::size_t(r)].vertexCount());
    }
    leaves[std::size_t(r)].origin = origin;
    packed[std::size_t(r)] = pack(leaves[std::size_t(r)]);
    sendCounts[std::size_t(r)] = (long long)packed[std::size_t(r)].size();
  }
  MPI_Alltoall(sendCounts.data(), 1, MPI_LONG_LONG, recvCounts.data(), 1, MPI_LONG_LONG, MPI_COMM_WORLD);
  // MPI_Alltoallv counts in ints: in bytes that would cap a rank's exchange at 2 GiB, so
  // each fragment travels as whole blocks of kBlock bytes (the tail padded).
  constexpr long long kBlock = 4096;
  const auto blocks = [](long long bytes) { return (bytes + kBlock - 1) / kBlock; };
  std::vector<int> sc(un), rc(un), sd(un), rd(un);
  long long sendBlocks = 0, recvBlocks = 0;
  for (int r = 0; r < n; ++r) {
    const auto u = std::size_t(r);
    if (sendBlocks > std::numeric_limits<int>::max() || recvBlocks > std::numeric_limits<int>::max()) break;
    sd[u] = int(sendBlocks);
    rd[u] = int(recvBlocks);
    sc[u] = int(blocks(sendCounts[u]));
    rc[u] = int(blocks(recvCounts[u]));
    sendBlocks += blocks(sendCounts[u]);
    recvBlocks += blocks(recvCounts[u]);
  }
  const bool fits = sendBlocks <= std::numeric_limits<int>::max() && recvBlocks <= std::numeric_limits<int>::max();
  together(mpi, [&] {
    if (!fits) throw Error("redistribute: more than 8 TiB to exchange on one rank (MPI_Alltoallv's int counts)");
  });
  std::vector<char> send(static_cast<std::size_t>(sendBlocks * kBlock)),
      recv(static_cast<std::size_t>(recvBlocks * kBlock));
  for (int r = 0; r < n; ++r)
    std::copy(packed[std::size_t(r)].begin(), packed[std::size_t(r)].end(),
              send.begin() + std::ptrdiff_t(sd[std::size_t(r)]) * kBlock);
  packed.clear();
  leaves.clear();
  MPI_Datatype block;
  MPI_Type_contiguous(int(kBlock), MPI_BYTE, &block);
  MPI_Type_commit(&block);
  MPI_Alltoallv(send.data(), sc.data(), sd.data(), block, recv.data(), rc.data(), rd.data(), block, MPI_COMM_WORLD);
  MPI_Type_free(&block);
  long long sendTotal = 0;
  for (long long c : sendCounts) sendTotal += c;
  out.bytesSent = double(sendTotal - sendCounts[std::size_t(mpi.rank())]);
  TetMesh mesh;
  mesh.origin = origin;
  mesh.sourcePath = path + "#rank" + std::to_string(mpi.rank());
  for (const std::string& name : names) mesh.arrays.push_back({name, {}, 0});
  for (int r = 0; r < n; ++r) unpackInto(recv.data() + std::ptrdiff_t(rd[std::size_t(r)]) * kBlock, mesh);
  io::weldCoincidentVertices(mesh);
  mesh.invalidate();
  return mesh;
}

}  // namespace

Redistributed redistributePvtu(const MpiSession& mpi, const std::string& path, const ReadOptions& options) {
  Redistributed out;
  const int n = mpi.size(), rank = mpi.rank();
  const auto un = static_cast<std::size_t>(n);
  auto t0 = Clock::now();
  std::vector<std::string> files;
  together(mpi, [&] { files = io::pvtuPieces(path); });
  std::vector<std::string> mine;
  for (std::size_t i = std::size_t(rank); i < files.size(); i += std::size_t(n)) mine.push_back(files[i]);
  out.piecesRead = mine.size();
  Bounds world;
  TetMesh local;
  // Reading: the origin every rank uses is the centre of the bounds over all of them.
  bool collectiveDone = false;
  const auto chooseOrigin = [&](const Bounds& b) {
    double lo[3] = {b.lo.x, b.lo.y, b.lo.z}, hi[3] = {-b.hi.x, -b.hi.y, -b.hi.z}, glo[3], ghi[3];
    MPI_Allreduce(lo, glo, 3, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
    MPI_Allreduce(hi, ghi, 3, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
    world.lo = {glo[0], glo[1], glo[2]};
    world.hi = {-ghi[0], -ghi[1], -ghi[2]};
    collectiveDone = true;
    return 0.5 * (world.lo + world.hi);
  };
  std::string readError;
  try {
    local = io::readPiecesInOrder(mine, options, chooseOrigin);
  } catch (const std::exception& e) {
    readError = e.what();
  }
  // A rank whose read failed before the origin's collective joins it now.
  if (!collectiveDone) chooseOrigin(Bounds{});
  if (const std::string first = mpi.agreeOnError(readError); !first.empty()) throw Error(first);
  out.stats.readSeconds = secondsSince(t0);

  // Every rank has the arrays by name (a rank without pieces takes rank 0's).
  int count = int(local.arrays.size());
  MPI_Bcast(&count, 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<std::string> names(static_cast<std::size_t>(count));
  for (int a = 0; a < count; ++a) {
    std::string name = rank == 0 ? local.arrays[std::size_t(a)].name : std::string();
    int len = int(name.size());
    MPI_Bcast(&len, 1, MPI_INT, 0, MPI_COMM_WORLD);
    name.resize(std::size_t(len));
    MPI_Bcast(name.data(), len, MPI_CHAR, 0, MPI_COMM_WORLD);
    names[std::size_t(a)] = name;
  }
  if (local.cellCount() == 0) {
    local.arrays.clear();
    for (const std::string& name : names) local.arrays.push_back({name, std::vector<float>(local.vertexCount()), 0});
  }
  together(mpi, [&] {
    if (local.arrays.size() != names.size()) throw Error("readPvtu: " + path + ": the pieces' point arrays differ");
  });

  // The whole mesh's summary: the cells read, the bounds, each array's range.
  out.summary.sourcePath = path;
  out.summary.bounds = world;
  out.stats.cellsRead = double(local.cellCount());
  unsigned long long cells = local.cellCount(), allCells = 0, verts = local.vertexCount(), allVerts = 0;
  MPI_Allreduce(&cells, &allCells, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  MPI_Allreduce(&verts, &allVerts, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  out.summary.cells = allCells;
  out.summary.vertices = allVerts;
  for (std::size_t a = 0; a < names.size(); ++a) {
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (float v : local.arrays[a].values) lo = std::min(lo, v), hi = std::max(hi, v);
    float glo = 0, ghi = 0;
    MPI_Allreduce(&lo, &glo, 1, MPI_FLOAT, MPI_MIN, MPI_COMM_WORLD);
    MPI_Allreduce(&hi, &ghi, 1, MPI_FLOAT, MPI_MAX, MPI_COMM_WORLD);
    out.summary.arrays.push_back(names[a]);
    out.summary.ranges.push_back({glo, ghi});
  }

  // The tree over the ranks, every rank clipping its own cells.
  t0 = Clock::now();
  const glm::dvec3 origin = local.origin;
  out.ranks.origin = origin;
  out.ranks.nodes.emplace_back();
  out.ranks.bricks.resize(un);
  std::vector<TetMesh> leaves(un);
  RankTree{mpi, out.ranks, leaves}.split(0, 0, n, glm::vec3(world.lo - origin), glm::vec3(world.hi - origin),
                                          std::move(local));
  out.stats.clipSeconds = secondsSince(t0);

  // Each leaf's cells to its rank.
  t0 = Clock::now();
  for (const TetMesh& leaf : leaves) out.stats.cellsClipped += double(leaf.cellCount());
  out.mesh = exchange(mpi, leaves, origin, names, path, out.stats);
  out.stats.exchangeSeconds = secondsSince(t0);
  // The ranks' boxes carry their cells, for the report and rankOrder.
  const std::vector<double> each = mpi.gather(double(out.mesh.cellCount()));
  for (std::size_t r = 0; r < each.size(); ++r) out.ranks.bricks[r].cells = std::size_t(each[r]);
  return out;
}

}  // namespace ptvr::mpi
