#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <vector>
#include <unistd.h>

#include "cli/Commands.h"
#include "cli/Options.h"
#include "core/Clock.h"
#include "core/Error.h"
#include "image/ImageIO.h"
#include "render/BrickedRenderer.h"
#include "render/Counters.h"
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
  std::vector<const TetMesh*> meshes{scene.mesh};
  if (bricked && bricked->partition() && bricked->partition()->bricks.size() > 1) {
    meshes.clear();
    for (const bricks::Brick& b : bricked->partition()->bricks) meshes.push_back(b.mesh.get());
  }
  std::size_t faces = 0;
  bool exact = true;
  for (const TetMesh* mesh : meshes) {
    const auto v = countSorterViolations(name, *mesh, sortViewFrom(scene.camera));
    if (!v) {
      std::cerr << "  visibility violations (" << name
                << "): not counted (a GL sorter; it sorts the same centroid keys as radix)\n";
      return;
    }
    faces += v->faces;
    exact = exact && v->exact;
  }
  std::cerr << "  visibility violations (" << name << "): " << faces << " interior faces"
            << (meshes.size() > 1 ? " (in " + std::to_string(meshes.size()) + " bricks' orders)" : "")
            << (exact ? " (the order is exact for this mesh and view)" : "") << "\n";
}

void printStats(const Scene& scene, const std::string& renderer, const FrameStats& stats,
                double loadSeconds, double frameSeconds, double writeSeconds) {
  std::ostream& os = std::cerr;
  os << "frame: renderer " << renderer << ", " << scene.width << "x" << scene.height << ", "
     << scene.mesh->cellCount() << " cells, array '" << scene.mesh->arrays[scene.array].name
     << "', tf '" << scene.tf.name << "' [" << scene.tf.lo() << ", " << scene.tf.hi()
     << "], unit distance " << scene.tf.unitDistance() << "\n";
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
  const double cells = double(std::max<std::size_t>(1, scene.mesh->cellCount()));
  // With bricks the host holds the mesh and its bricks.
  const double hostBytes = double(scene.mesh->hostBytes()) + std::max(0.0, stats.counter(counter::kBrickHostBytes, 0));
  os << "  bytes per tet: host " << std::setprecision(1) << std::fixed << hostBytes / cells;
  if (const double gpu = stats.counter(counter::kGpuBytes); gpu >= 0) os << ", gpu " << gpu / cells;
  os << "\n";
  os.unsetf(std::ios::floatfield);
  for (const auto& n : stats.notes) os << "  note: " << n << "\n";
  // What the reader did, e.g. "point arrays loaded: 1 of 7 (...)" (render reads only the
  // mapped array; `ptvr info` reads them all).
  for (const auto& n : scene.mesh->readerNotes) os << "  reader: " << n << "\n";
  os << "camera: " << scene::cameraArgs(scene.camera) << "\n";
}

}  // namespace

Run addRenderCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Render a mesh to an image (PNG: 8-bit over the "
                                           "background; EXR: float premultiplied RGBA)");
  auto view = std::make_shared<scene::ViewOptions>();
  auto out = std::make_shared<std::string>();
  auto progress = std::make_shared<bool>(false);
  addViewOptions(*cmd, *view);
  cmd->add_option("-o,--output", *out, "Output image, .png or .exr (written atomically)")->required();
  cmd->add_flag("--progress", *progress, "Show a progress bar (default: when stderr is a terminal)");
  return [cmd, view, out, progress]() -> int {
    if (!*cmd) return -1;
    const auto t0 = Clock::now();
    const TetMesh mesh = scene::loadMesh(view->mesh, scene::ArraysNeeded::Mapped);
    const glm::dvec3 background = scene::parseBackground(view->background);
    const double loadSeconds = secondsSince(t0);

    // The frame path Python's ptvr.render takes too (scene/FrameRenderer.h).
    scene::FrameRenderer frameRenderer;
    const scene::Frame frame = frameRenderer.render(mesh, *view, *progress || isatty(STDERR_FILENO));
    const Scene& scene = frame.scene;
    const ImageRGBA& image = frame.image;
    const FrameStats& stats = frame.stats;
    const RendererOptions& ro = frame.rendererOptions;

    const auto t1 = Clock::now();
    writeImage(image, *out, glm::vec3(background));
    const double writeSeconds = secondsSince(t1);
    if (view->stats) {
      printStats(scene, frame.renderer, stats, loadSeconds, frame.seconds, writeSeconds);
      printViolations(scene, frame.renderer, ro, frameRenderer.renderer());
    }
    std::cerr << "ptvr render: wrote " << *out << " (" << scene.width << "x" << scene.height
              << ", " << frame.renderer << ")\n";
    return 0;
  };
}

}  // namespace ptvr::cli
