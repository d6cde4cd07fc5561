#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>
#include <unistd.h>

#include "cli/Commands.h"
#include "cli/Options.h"
#include "core/Clock.h"
#include "core/Error.h"
#include "io/NumberFormat.h"
#include "image/ImageIO.h"
#include "render/BrickedRenderer.h"
#include "render/Counters.h"
#ifdef PTVR_WITH_MPI
#include "cli/CompositeOption.h"
#include "mpi/DistributedRender.h"
#endif
#include "scene/BrickCacheBuild.h"
#include "scene/FrameRenderer.h"
#include "scene/ViewArgs.h"
#include "sort/Sorter.h"

namespace ptvr::cli {

namespace {

// For renderers that draw in a sorter's order: how many interior faces that order draws
// the wrong way round in this view (one extra sort, outside the frame's timings).
// The violations of the order the renderer drew in: of each brick's own order when it
// drew in bricks (cutting must add none inside a brick).
void printViolations(const Scene& scene, const std::string& renderer, const RendererOptions& ro,
                     const Renderer* drew) {
  const auto& entry = RendererRegistry::instance().entries().at(renderer);
  if (!entry.usesSorter()) return;
  const std::string name = ro.sorter.empty() ? entry.defaultSorter : ro.sorter;
  const auto* bricked = dynamic_cast<const BrickedRenderer*>(drew);
  const bricks::BrickPartition* partition = bricked ? bricked->partition() : nullptr;
  const bool inBricks = partition && (partition->bricks.size() > 1 || !scene.mesh);
  std::size_t faces = 0;
  bool exact = true;
  const std::size_t count = inBricks ? partition->bricks.size() : 1;
  for (std::size_t b = 0; b < count; ++b) {
    // A brick on disk is read for it, one at a time.
    const std::shared_ptr<const TetMesh> held = inBricks ? partition->mesh(b) : nullptr;
    const TetMesh& mesh = inBricks ? *held : *scene.mesh;
    const auto v = countSorterViolations(name, mesh, sortViewFrom(scene.camera));
    if (!v) {
      std::cerr << "  visibility violations (" << name
                << "): not counted (a GL sorter; it sorts the same centroid keys as radix)\n";
      return;
    }
    faces += v->faces;
    exact = exact && v->exact;
  }
  std::cerr << "  visibility violations (" << name << "): " << faces << " interior faces"
            << (inBricks ? " (in " + std::to_string(count) + " bricks' orders)" : "")
            << (exact ? " (the order is exact for this mesh and view)" : "") << "\n";
}

// What --stats says of the mesh: the one loaded, or the brick cache's summary.
struct MeshLines {
  std::size_t cells = 0;
  std::string array;
  double hostBytes = 0;  // the mesh's (0 when it is not held)
  std::vector<std::string> readerNotes;
};

void printStats(const Scene& scene, const MeshLines& mesh, const std::string& renderer, const FrameStats& stats,
                double loadSeconds, double frameSeconds, double writeSeconds) {
  std::ostream& os = std::cerr;
  os << "frame: renderer " << renderer << ", " << scene.width << "x" << scene.height << ", " << mesh.cells
     << " cells, array '" << mesh.array << "', tf '" << scene.tf.name << "' [" << scene.tf.lo() << ", "
     << scene.tf.hi() << "], unit distance " << scene.tf.unitDistance() << "\n";
  os << std::fixed << std::setprecision(2);
  os << "  load   " << std::setw(10) << loadSeconds * 1e3 << " ms\n";
  for (const auto& [name, s] : stats.phases)
    os << "  " << std::left << std::setw(7) << name << std::right << std::setw(10) << s * 1e3
       << " ms\n";
  os << "  write  " << std::setw(10) << writeSeconds * 1e3 << " ms\n";
  // The whole frame call (scene, renderer and its context, every phase): what Python's
  // ptvr.render pays too, as its stats["frame_seconds"].
  os << "  frame  " << std::setw(10) << frameSeconds * 1e3 << " ms (scene, renderer, phases)\n";
  for (const auto& [name, v] : stats.counters) {
    os << "  " << name << ": ";
    if (v == std::floor(v) && std::abs(v) < 1e15)
      os << std::setprecision(0) << v << "\n";
    else
      os << std::setprecision(6) << std::defaultfloat << v << std::fixed << "\n";
  }
  os.unsetf(std::ios::floatfield);
  // Per tetrahedron of the mesh: what the host holds (derived data included) and what the
  // renderer holds on the GPU (its "gpu bytes": mesh, order, tables and framebuffer).
  const double cells = double(std::max<std::size_t>(1, mesh.cells));
  // With bricks the host holds the mesh (unless they are on disk) and its bricks.
  const double hostBytes = mesh.hostBytes + std::max(0.0, stats.counter(counter::kBrickHostBytes, 0));
  os << "  bytes per tet: host " << std::setprecision(1) << std::fixed << hostBytes / cells;
  if (const double gpu = stats.counter(counter::kGpuBytes); gpu >= 0) os << ", gpu " << gpu / cells;
  os << "\n";
  os.unsetf(std::ios::floatfield);
  for (const auto& n : stats.notes) os << "  note: " << n << "\n";
  // What the reader did, e.g. "point arrays loaded: 1 of 7 (...)" (render reads only the
  // mapped array; `ptvr info` reads them all).
  for (const auto& n : mesh.readerNotes) os << "  reader: " << n << "\n";
  os << "camera: " << scene::cameraArgs(scene.camera) << "\n";
}

#ifdef PTVR_WITH_MPI
// `mpirun -np N ptvr render`: every rank draws its bricks, IceT composites, rank 0 writes
// the image and prints --stats (ranks, each rank's share and times, the composite).
int renderDistributed(const mpi::MpiSession& session, const scene::ViewOptions& view, const std::string& out,
                      const std::string& cacheDir, const std::string& composite, bool progress) {
  const auto t0 = Clock::now();
  const glm::dvec3 background = scene::parseBackground(view.background);
  const mpi::DistributedFrame frame = mpi::renderDistributed(session, view, cacheDir, composite, progress);
  const double frameSeconds = secondsSince(t0);
  if (session.rank() != 0) return 0;
  const auto t1 = Clock::now();
  writeImage(frame.image, out, glm::vec3(background));
  const double writeSeconds = secondsSince(t1);
  if (view.stats) {
    printStats(frame.scene, {frame.cells, frame.array, 0, {}}, frame.renderer, frame.stats, 0, frameSeconds,
               writeSeconds);
    std::ostream& os = std::cerr;
    os << "ranks: " << session.size() << " (rank 0's counters above; IceT single-image strategy "
       << frame.composite.strategy << ")\n";
    os << std::fixed << std::setprecision(2);
    for (std::size_t r = 0; r < frame.ranks.size(); ++r) {
      const mpi::RankReport& rr = frame.ranks[r];
      os << "  rank " << r << ": " << std::setprecision(0) << rr.bricks << " bricks, " << rr.cells << " cells, load "
         << std::setprecision(2) << rr.loadSeconds * 1e3 << " ms";
      if (const auto& red = rr.redistribution)
        os << " (read " << red->readSeconds * 1e3 << " ms, clip " << red->clipSeconds * 1e3 << " ms, exchange "
           << red->exchangeSeconds * 1e3 << " ms; cells read " << std::setprecision(0) << red->cellsRead
           << ", clipped " << red->cellsClipped << ", sent " << red->cellsSent << " with " << red->verticesSent
           << " vertices, " << red->bytesSent << " bytes)" << std::setprecision(2);
      os << ", render " << rr.renderSeconds * 1e3 << " ms\n";
    }
    os << "  composite " << std::setw(10) << frame.composite.seconds * 1e3 << " ms (IceT "
       << frame.composite.icetSeconds * 1e3 << " ms, rank 0 sent " << std::setprecision(0)
       << frame.composite.bytesSent << " bytes)\n";
    os.unsetf(std::ios::floatfield);
  }
  std::cerr << "ptvr render: wrote " << out << " (" << frame.scene.width << "x" << frame.scene.height << ", "
            << frame.renderer << ", " << session.size() << " ranks)\n";
  return 0;
}
#endif

}  // namespace

Run addRenderCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", std::string("Render a mesh to an image (PNG: 8-bit over the "
                                                       "background; EXR: float premultiplied RGBA)") +
#ifdef PTVR_WITH_MPI
                                               "; under mpirun -np N, sort-last over N ranks, composited by IceT"
#else
                                               "; this build has no MPI front end (MPI or IceT was not found)"
#endif
                                 );
  auto view = std::make_shared<scene::ViewOptions>();
  auto out = std::make_shared<std::string>();
  auto progress = std::make_shared<bool>(false);
  auto cacheDir = std::make_shared<std::string>();
  addViewOptions(*cmd, *view);
  cmd->add_option("-o,--output", *out, "Output image, .png or .exr (written atomically)")->required();
  cmd->add_flag("--progress", *progress, "Show a progress bar (default: when stderr is a terminal)");
  cmd->add_option("--brick-cache", *cacheDir,
                  "Draw the mesh's bricks from the brick cache DIR, without reading the mesh (docs/brick-cache.md). "
                  "A cache that is absent, stale (the mesh file, its reader options or the budget changed), "
                  "truncated or corrupt is written anew first, which needs --brick-cells or --gpu-memory; "
                  "`ptvr convert --bricks DIR` writes one ahead")
      ->group("Bricks");
  auto composite = std::make_shared<std::string>("auto");
#ifdef PTVR_WITH_MPI
  addCompositeOption(cmd, *composite, "every rank draws its bricks; IceT blends the ranks' float images in visibility order");
#endif
  return [cmd, view, out, progress, cacheDir, composite]() -> int {
    if (!*cmd) return -1;
    const bool showProgress = *progress || isatty(STDERR_FILENO);
#ifdef PTVR_WITH_MPI
    if (const mpi::MpiSession* session = mpi::MpiSession::current())
      return renderDistributed(*session, *view, *out, *cacheDir, *composite, showProgress);
#endif
    const auto t0 = Clock::now();
    const glm::dvec3 background = scene::parseBackground(view->background);
    // The mesh, or the brick cache in its place.
    std::optional<TetMesh> mesh;
    bricks::BrickCache::Opened cache;
    MeshLines lines;
    if (cacheDir->empty()) {
      mesh = scene::loadMesh(view->mesh, scene::ArraysNeeded::Mapped);
    } else {
      cache = scene::openBrickCache(*view, *cacheDir, showProgress);
    }
    const double loadSeconds = secondsSince(t0);

    // The frame path Python's ptvr.render takes too (scene/FrameRenderer.h).
    scene::FrameRenderer frameRenderer;
    const scene::Frame frame = mesh ? frameRenderer.render(*mesh, *view, showProgress)
                                    : frameRenderer.render(cache, *view, showProgress);
    const Scene& scene = frame.scene;
    if (mesh) {
      lines = {mesh->cellCount(), mesh->arrays[scene.array].name, double(mesh->hostBytes()), mesh->readerNotes};
    } else {
      const MeshSummary& s = cache.cache->summary();
      lines = {s.cells, s.arrays[scene.array], 0, {"brick cache " + *cacheDir + ": " +
                                                   std::to_string(cache.partition->bricks.size()) + " bricks, " +
                                                   io::mib(cache.cache->dataBytes()) + ", opened and checked in " +
                                                   std::to_string(int(cache.seconds * 1e3)) + " ms"}};
    }

    const auto t1 = Clock::now();
    writeImage(frame.image, *out, glm::vec3(background));
    const double writeSeconds = secondsSince(t1);
    if (view->stats) {
      printStats(scene, lines, frame.renderer, frame.stats, loadSeconds, frame.seconds, writeSeconds);
      printViolations(scene, frame.renderer, frame.rendererOptions, frameRenderer.renderer());
    }
    std::cerr << "ptvr render: wrote " << *out << " (" << scene.width << "x" << scene.height
              << ", " << frame.renderer << ")\n";
    return 0;
  };
}

}  // namespace ptvr::cli
