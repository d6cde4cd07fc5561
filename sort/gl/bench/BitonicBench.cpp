// Google Benchmark of the GL compute bitonic sorter on an EGL headless context (llvmpipe
// here), per pass variant, on Kuhn grids of ~10K, 100K and 1M cells, cycling through 8
// perspective views. One sort per iteration: keys + bitonic passes + order extraction,
// ended by glFinish (wall clock; GL timer queries under-report on llvmpipe). The
// `readback_ms` counter is the mean cost of reading the order back to the CPU, measured
// in the `+readback` cases (whose time includes it). Not a test. Run, e.g.:
//   ptvr_bitonic_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// items_per_second is cells sorted per second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <random>

#include "gl/Context.h"
#include "sort/gl/BitonicSorter.h"
#include "sort/testing/SyntheticMeshes.h"

namespace {

using namespace ptvr;

Context& context() {
  static std::unique_ptr<Context> c = createHeadlessContext("egl");
  c->makeCurrent();
  return *c;
}

void sortOnce(benchmark::State& state, BitonicVariant variant, bool readback) {
  (void)context();
  const TetMesh& mesh = testing::kuhnGridWithAbout(state.range(0));
  BitonicSorter sorter(DepthKeyKind::centroid, {variant, readback});
  sorter.prepare(mesh);
  std::vector<SortView> views;
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 d = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
    views.push_back({mesh.bounds().center() - 3.0 * mesh.bounds().radius() * d, d, false});
  }
  (void)sorter.sort(views[0]);  // first use: driver-side allocations
  std::size_t i = 0;
  double readbackSeconds = 0;
  int dispatches = 0;
  for (auto _ : state) {
    SortResult r = sorter.sort(views[i++ % views.size()]);
    benchmark::DoNotOptimize(r.order.data());
    readbackSeconds += sorter.lastTimings().readback;
    dispatches = sorter.lastTimings().dispatches;
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(mesh.cellCount()));
  state.counters["cells"] = double(mesh.cellCount());
  state.counters["dispatches"] = dispatches;
  state.counters["readback_ms"] = 1e3 * readbackSeconds / double(state.iterations());
}

const int registered = [] {
  for (const auto variant : {BitonicVariant::global, BitonicVariant::fused, BitonicVariant::local})
    for (const bool readback : {false, true})
      benchmark::RegisterBenchmark(
          ("bitonic/" + toString(variant) + (readback ? "+readback" : "")).c_str(), sortOnce,
          variant, readback)
          ->RangeMultiplier(10)
          ->Range(10000, 1000000)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
