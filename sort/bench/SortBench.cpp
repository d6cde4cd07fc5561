// Google Benchmark of every registered sorter, with each depth key, on Kuhn grids of
// ~10K ... ~4M cells, one sort per iteration (keys + sort; MPVONC: orientation +
// topological sort), cycling through 8 perspective views. The `violations` counter is
// countVisibilityViolations of the first view (on this grid the power key's come only
// from ties inside a cube). Not a test. Run, e.g.:
//   ptvr_sort_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//   ptvr_sort_bench --benchmark_filter='sort/.*/1000000$'
// items_per_second is cells sorted per second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <random>

#include "sort/Sorter.h"
#include "sort/testing/SyntheticMeshes.h"

namespace {

using namespace ptvr;

// The benchmark grid with its adjacency built, so prepare() timings leave it out.
const TetMesh& gridWithAbout(std::int64_t cells) {
  const TetMesh& m = testing::kuhnGridWithAbout(cells);
  (void)m.neighbors();
  return m;
}

std::vector<SortView> views(const TetMesh& mesh) {
  std::vector<SortView> v;
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 d = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
    v.push_back({mesh.bounds().center() - 3.0 * mesh.bounds().radius() * d, d, false});
  }
  return v;
}

void sortOnce(benchmark::State& state, const std::string& name, const std::string& key) {
  const TetMesh& mesh = gridWithAbout(state.range(0));
  SorterOptions options;
  options.key = key;
  auto sorter = createSorter(name, options);
  sorter->prepare(mesh);
  const auto vs = views(mesh);
  std::size_t i = 0, violations = 0;
  for (auto _ : state) {
    SortResult r = sorter->sort(vs[i++ % vs.size()]);
    benchmark::DoNotOptimize(r.order.data());
    if (i == 1) violations = countVisibilityViolations(mesh, vs[0], r.order);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(mesh.cellCount()));
  state.counters["cells"] = double(mesh.cellCount());
  state.counters["violations"] = double(violations);
}

void prepareOnce(benchmark::State& state, const std::string& name) {
  const TetMesh& mesh = gridWithAbout(state.range(0));
  for (auto _ : state) {
    auto sorter = createSorter(name);
    sorter->prepare(mesh);
    benchmark::DoNotOptimize(sorter.get());
  }
}

// What MPVONC's prepare() costs on a fresh mesh: the mesh's own adjacency and convexity
// check (TetMesh::boundaryConvex is O(boundary faces × boundary vertices)).
void meshDerived(benchmark::State& state) {
  TetMesh mesh = gridWithAbout(state.range(0));
  for (auto _ : state) {
    mesh.invalidate();
    (void)mesh.neighbors();
    benchmark::DoNotOptimize(mesh.boundaryConvex());
  }
}
BENCHMARK(meshDerived)->Name("mesh/neighbors+boundaryConvex")->RangeMultiplier(10)
    ->Range(10000, 1000000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

const int registered = [] {
  for (const auto& name : sorterNames()) {
    if (createSorter(name)->needsGL()) continue;  // bitonic: ptvr_bitonic_bench (sort/gl/bench)
    for (const std::string key : {"centroid", "power"})
      benchmark::RegisterBenchmark(("sort/" + name + ":" + key).c_str(), sortOnce, name, key)
          ->RangeMultiplier(10)
          ->Range(10000, 1000000)
          ->Arg(4000000)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    benchmark::RegisterBenchmark(("prepare/" + name).c_str(), prepareOnce, name)
        ->Arg(1000000)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);
  }
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
