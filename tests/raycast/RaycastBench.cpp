// ptvr_raycast_bench: the raycast CPU backend's walk variants on one scene, side by side
// in one process (not a test). Each round renders one frame with every variant in turn;
// the median over rounds of each variant's CPU time (process, all threads) and wall time
// is printed, with the frame's counters, and the images are checked to be equal.
//   ptvr_raycast_bench MESH [--q Q] [--array A] [--tf T] [--azimuth A] [--elevation E]
//                      [--size W,H] [--rounds N] [--threads N] [--max-opacity X]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "raycast/RaycastRenderer.h"
#include "render/Counters.h"
#include "scene/ViewOptions.h"

using namespace ptvr;

namespace {

double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
double wallSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double counterOf(const FrameStats& s, const char* name) {
  for (const auto& [n, v] : s.counters)
    if (n == name) return v;
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s MESH [--q Q] [--array A] [--tf T] [--azimuth A] [--elevation E] "
                         "[--size W,H] [--rounds N] [--threads N] [--max-opacity X]\n", argv[0]);
    return 2;
  }
  scene::ViewOptions view;
  view.mesh.path = argv[1];
  int rounds = 5, threads = 0;
  float maxOpacity = RaycastConfig{}.maxOpacity;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--q") view.mesh.qFile = v;
    else if (k == "--array") view.mesh.array = v;
    else if (k == "--tf") view.tf.tf = v;
    else if (k == "--azimuth") view.camera.azimuth = std::atof(v.c_str());
    else if (k == "--elevation") view.camera.elevation = std::atof(v.c_str());
    else if (k == "--size") view.size = v;
    else if (k == "--rounds") rounds = std::atoi(v.c_str());
    else if (k == "--threads") threads = std::atoi(v.c_str());
    else if (k == "--max-opacity") maxOpacity = float(std::atof(v.c_str()));
    else { std::fprintf(stderr, "unknown option %s\n", k.c_str()); return 2; }
  }
  const TetMesh mesh = scene::loadMesh(view.mesh, scene::ArraysNeeded::Mapped);
  const Scene s = scene::makeScene(mesh, view);
  struct Variant {
    const char* name;
    std::unique_ptr<RaycastRenderer> renderer;
    std::vector<double> cpu, wall;
    ImageRGBA image;
    FrameStats stats;
  };
  std::vector<Variant> variants;
  auto add = [&](const char* name, RaycastKernel kernel) {
    variants.push_back({name, std::make_unique<RaycastRenderer>(RaycastConfig{
                                  .maxOpacity = maxOpacity, .threads = threads, .kernel = kernel}),
                        {}, {}, {}, {}});
  };
  add("one ray at a time", RaycastKernel::OneRay);
  add("packets, omp simd", RaycastKernel::OmpSimd);
  add("packets, xsimd SSE2", RaycastKernel::Sse2);
  add("packets, xsimd AVX2", RaycastKernel::Avx2);
  for (auto& v : variants) {  // warm-up: prepare and cull
    FrameStats st;
    v.renderer->render(s, st);
  }
  for (int r = 0; r < rounds; ++r)
    for (auto& v : variants) {
      FrameStats st;
      const double c0 = cpuSeconds(), w0 = wallSeconds();
      v.image = v.renderer->render(s, st);
      v.cpu.push_back(cpuSeconds() - c0);
      v.wall.push_back(wallSeconds() - w0);
      v.stats = st;
    }
  std::printf("%s: %dx%d, %zu cells, %d rounds\n", view.mesh.path.c_str(), s.width, s.height,
              mesh.cellCount(), rounds);
  for (const auto& v : variants)
    std::printf("  %-28s cpu %7.1f ms  wall %7.1f ms  steps %.0f (%.1f per ray, %.0f transparent) "
                "pieces %.0f terminated %.0f\n",
                v.name, 1e3 * median(v.cpu), 1e3 * median(v.wall),
                counterOf(v.stats, counter::kCellSegments), counterOf(v.stats, counter::kStepsPerRay),
                counterOf(v.stats, counter::kTransparentSteps), counterOf(v.stats, counter::kPieces),
                counterOf(v.stats, counter::kTerminatedRays));
  bool same = true;
  for (const auto& v : variants) same = same && v.image.pixels == variants[0].image.pixels;
  std::printf("  images %s\n", same ? "identical" : "DIFFER");
  return same ? 0 : 1;
}
