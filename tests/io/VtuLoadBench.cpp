// Not a test: where the time of loading a .vtu goes, ptvr's appended-data decoder beside
// VTK's reader, on the same file in one process (median of `runs`, CPU time beside wall).
//   ptvr_vtu_load_bench FILE.vtu [runs=5]
// Phases: decode (readVtu's fast path, or readVtuWithVtk), finish (finishMesh: the input
// checks and quality counts every reader's mesh goes through), and readMesh as a whole
// (what `ptvr render` pays; it picks the fast path when it applies).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "core/Clock.h"
#include "io/InputChecks.h"
#include "io/MappedFile.h"
#include "io/MeshReader.h"
#include "io/VtuAppendedReader.h"
#include "io/VtuReader.h"

using namespace ptvr;

namespace {

struct Timing {
  double wall = 0, cpu = 0;
};

Timing timeOnce(const std::function<void()>& f) {
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  f();
  return {secondsSince(t0), double(std::clock() - c0) / CLOCKS_PER_SEC};
}

void report(const char* name, const std::function<void()>& f, int runs) {
  std::vector<double> wall, cpu;
  for (int i = 0; i < runs; ++i) {
    const Timing t = timeOnce(f);
    wall.push_back(t.wall);
    cpu.push_back(t.cpu);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  std::printf("  %-28s median %8.1f ms wall (min %8.1f), %8.1f ms CPU\n", name, 1e3 * wall[wall.size() / 2],
              1e3 * wall[0], 1e3 * cpu[cpu.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: ptvr_vtu_load_bench FILE.vtu [runs=5]\n");
    return 2;
  }
  const std::string path = argv[1];
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  ReadOptions options;
  options.firstArrayOnly = true;  // what render, bench and play ask for
  const TetMesh probe = readMesh(path, options);
  std::printf("%s: %zu tetrahedra, %zu vertices, %d runs\n", path.c_str(), probe.cellCount(), probe.vertexCount(),
              runs);
  report("decode: ptvr (appended data)", [&] {
    const io::MappedFile file(path);
    const auto fast = io::readVtuAppended(file.bytes(), path, options);
    if (!fast.mesh) std::printf("    (declined: %s)\n", fast.declined.c_str());
  }, runs);
  report("decode: VTK reader", [&] { (void)io::readVtuWithVtk(path, options); }, runs);
  report("finishMesh (checks)", [&] {
    TetMesh m = io::readVtu(path, options);
    const Timing t = timeOnce([&] { io::finishMesh(m, options, "bench"); });
    (void)t;
  }, 1);
  {
    std::vector<double> finish;
    for (int i = 0; i < runs; ++i) {
      TetMesh m = io::readVtu(path, options);
      finish.push_back(timeOnce([&] { io::finishMesh(m, options, "bench"); }).wall);
    }
    std::sort(finish.begin(), finish.end());
    std::printf("  %-28s median %8.1f ms wall\n", "finishMesh alone", 1e3 * finish[finish.size() / 2]);
  }
  report("readMesh (as render loads)", [&] { (void)readMesh(path, options); }, runs);
  return 0;
}
