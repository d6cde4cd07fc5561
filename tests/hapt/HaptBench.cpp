// Not a test: per-phase timings of the HAPT renderer on a Kuhn-split n³ grid at size²,
// every interpolation × integration mode, median of `frames` frames (after one warm-up,
// which also prepares the sorter).
//   ptvr_hapt_bench [n=55] [frames=3] [backend=egl] [sorter=radix] [modes=all|exact-ppi,...]
//                   [size=512] [fetch=ssbo|texbuffer|both] [projection=gs|compute|cpu|all]
//                   [draw=fetch-indexed|varyings-indexed|fetch-unindexed|varyings-unindexed|all]
// Modes: {exact,hapt}-{ppi,table,linear}, and {exact,hapt}-const (the fragment stage
// writes a constant: what projection, rasterisation and blending cost); `all` runs the
// six integrating modes. Several modes, comma-separated, run side by side in one process.
// fetch: the geometry stage reads the mesh from shader storage buffers (the renderer's
// path) or texture buffers (HaptConfig::textureBuffers); `both` runs each mode twice.
// projection: where cells are projected (HaptConfig::projection, comma-separated or
// `all`; compute and cpu take the exact modes only, the hapt modes are skipped for them).
// draw (compute and cpu): the fragment stage reads the cell's flat data from its record
// or gets it as varyings; the corners are drawn indexed (4 vertices a cell) or as 6.
#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "hapt/HaptParams.h"
#include "hapt/HaptRenderer.h"
#include "sort/gl/GlSorters.h"
#include "sort/testing/SyntheticMeshes.h"

using namespace ptvr;

static TetMesh grid(int n) {
  // The unit cube in n³ Kuhn cells, the same builder the sorter tests use.
  TetMesh m = ptvr::testing::kuhnGrid(n, n, n, 1.0 / double(n));
  std::vector<glm::dvec3> world;
  for (std::size_t v = 0; v < m.vertexCount(); ++v) world.push_back(m.worldPosition(std::uint32_t(v)));
  PointArray a{"r", {}};
  for (const auto& w : world) a.values.push_back(float(glm::length(w - glm::dvec3(0.5))));
  m.arrays = {a};
  return m;
}

// Renders a warm-up frame, then `frames` frames each turned by 1° (so each sorts again),
// and prints the medians of the total, the CPU time and every phase.
static void timeFrames(const HaptConfig& config, Scene& scene, int frames) {
  HaptRenderer r(config);
  FrameStats warm;
  r.render(scene, warm);
  std::map<std::string, std::vector<double>> phases;
  std::vector<double> totals, cpu;
  for (int f = 0; f < frames; ++f) {
    scene.camera.azimuth(1);  // a new view each frame: the sort is redone
    FrameStats s;
    const std::clock_t c0 = std::clock();
    r.render(scene, s);
    // CPU time of all threads (llvmpipe's included): steadier than wall time on a
    // shared machine, but counts spinning too.
    cpu.push_back(double(std::clock() - c0) / CLOCKS_PER_SEC);
    for (const auto& [name, sec] : s.phases) phases[name].push_back(sec);
    totals.push_back(s.total());
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::printf(" total %.3f s (cpu %.3f s) |", median(totals), median(cpu));
  for (const auto& [name, v] : phases) std::printf(" %s %.3f", name.c_str(), median(v));
  std::printf("\n");
  std::fflush(stdout);
}

int main(int argc, char** argv) {
  registerGlSorters();  // [sorter] may be bitonic
  const int n = argc > 1 ? std::atoi(argv[1]) : 55;
  const int frames = argc > 2 ? std::atoi(argv[2]) : 3;
  const std::string backend = argc > 3 ? argv[3] : "egl";
  const std::string sorter = argc > 4 ? argv[4] : "radix";
  const std::string only = argc > 5 ? argv[5] : "all";
  const int size = argc > 6 ? std::atoi(argv[6]) : 512;
  const std::string fetch = argc > 7 ? argv[7] : "ssbo";
  const std::string projections = argc > 8 ? argv[8] : "gs";
  // Projection compute|cpu, profiling of the record draw (HaptConfig::recordFetch,
  // indexedCorners): a comma-separated list of fetch-indexed, varyings-indexed,
  // fetch-unindexed, varyings-unindexed, or `all`.
  const std::string recordDraw = argc > 9 ? argv[9] : "varyings-indexed";
  std::vector<std::string> recordDraws;
  for (const char* d : {"fetch-indexed", "varyings-indexed", "fetch-unindexed", "varyings-unindexed"})
    if (recordDraw == "all" || ("," + recordDraw + ",").find(std::string(",") + d + ",") != std::string::npos)
      recordDraws.push_back(d);
  if (recordDraws.empty()) {
    std::fprintf(stderr, "ptvr_hapt_bench: record draw '%s': valid: fetch-indexed, varyings-indexed, "
                 "fetch-unindexed, varyings-unindexed, all\n", recordDraw.c_str());
    return 2;
  }
  std::vector<bool> fetchModes;
  if (fetch == "ssbo" || fetch == "both") fetchModes.push_back(false);
  if (fetch == "texbuffer" || fetch == "both") fetchModes.push_back(true);
  if (fetchModes.empty()) {
    std::fprintf(stderr, "ptvr_hapt_bench: fetch '%s': valid: ssbo, texbuffer, both\n", fetch.c_str());
    return 2;
  }
  const TetMesh mesh = grid(n);
  Scene scene;
  scene.mesh = &mesh;
  scene.camera = Camera::reset(mesh.bounds());
  scene.camera.azimuth(30);
  scene.camera.elevation(20);
  scene.camera.orthogonalizeViewUp();
  scene.camera.resetClippingRange(mesh.bounds());
  scene.tf = TransferFunction({{0.0, {1, 0, 0}, 0.0}, {0.3, {1, 1, 0}, 4.0},
                               {0.35, {0, 1, 0}, 0.2}, {0.6, {0, 0, 1}, 2.0}}, 1.0);
  scene.width = scene.height = size;
  std::printf("grid %d^3: %zu tets, %dx%d, backend %s, sorter %s, median of %d\n", n,
              mesh.cellCount(), size, size, backend.c_str(), sorter.c_str(), frames);
  auto selected = [&](const std::string& mode, bool constant) {
    if (only == "all") return !constant;
    return ("," + only + ",").find("," + mode + ",") != std::string::npos;
  };
  for (auto interp : {HaptInterpolation::Exact, HaptInterpolation::Hapt})
    for (int variant = 0; variant < 5; ++variant) {
      const bool constant = variant == 4;
      const auto integ = variant == 1   ? HaptIntegration::PsiTable
                         : variant == 2 ? HaptIntegration::Linear
                         : variant == 3 ? HaptIntegration::Preint
                                        : HaptIntegration::Ppi;
      const std::string mode = std::string(valueName(interp)) + "-" +
                               (constant ? std::string("const") : std::string(valueName(integ)));
      if (!selected(mode, constant)) continue;
      for (const bool textureBuffers : fetchModes)
      for (const auto projection : {HaptProjection::Gs, HaptProjection::Compute, HaptProjection::Cpu}) {
      const std::string projectionName(valueName(projection));
      if (projections != "all" &&
          ("," + projections + ",").find("," + projectionName + ",") == std::string::npos)
        continue;
      if (projection != HaptProjection::Gs && interp != HaptInterpolation::Exact) continue;
      for (const std::string& draw : projection == HaptProjection::Gs ? std::vector<std::string>{"-"} : recordDraws) {
        const HaptConfig config{.backend = backend, .sorter = sorter, .interpolation = interp,
                                .integration = integ, .constantFragment = constant,
                                .textureBuffers = textureBuffers, .projection = projection,
                                .recordFetch = draw.find("varyings") == std::string::npos,
                                .indexedCorners = draw.find("unindexed") == std::string::npos};
        std::printf("  interp %-5s integrate %-6s fetch %-9s projection %-7s draw %-18s",
                    valueName(interp).data(), mode.c_str() + mode.find('-') + 1,
                    textureBuffers ? "texbuffer" : "ssbo", projectionName.c_str(), draw.c_str());
        timeFrames(config, scene, frames);
      }
      }
    }
}
