// ptvr_make_grid: writes the synthetic benchmark mesh of the issues' targets, a Kuhn-split
// N³ grid of unit cubes (6 tetrahedra per cube, ~6N³ cells; N = 55 gives 998,250), with a
// smooth scalar field, as a .vtu that `ptvr render` and `ptvr bench` read like any mesh.
//   ptvr_make_grid 55 /tmp/kuhn55.vtu
// --turned turns it off the axes, so that the axis-aligned cuts of bricks clip its cells.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "core/Error.h"
#include "io/MeshWriter.h"
#include "sort/testing/SyntheticMeshes.h"

int main(int argc, char** argv) {
  const bool turned = argc == 4 && std::string(argv[3]) == "--turned";
  if ((argc != 3 && !turned) || std::string(argv[1]) == "--help") {
    std::fprintf(stderr,
                 "usage: ptvr_make_grid N OUT.vtu [--turned]\n"
                 "  N³ unit cubes split into 6 Kuhn tetrahedra each, scalar 'field' = a sum of\n"
                 "  a radial falloff and two waves, in [0,1]-ish; N = 55 is the ~1M-tet target grid.\n"
                 "  --turned: turned 20° about z and 35° about x (no vertex plane is axis-aligned)\n");
    return argc == 2 ? 0 : 2;
  }
  char* end = nullptr;
  const long n = std::strtol(argv[1], &end, 10);
  if (*end != '\0' || n < 1 || n > 400) {
    std::fprintf(stderr, "ptvr_make_grid: N must be a whole number in 1..400, not '%s'\n", argv[1]);
    return 2;
  }
  try {
    ptvr::TetMesh mesh = turned ? ptvr::testing::turnedBenchGrid(int(n)) : ptvr::testing::benchGrid(int(n));
    mesh.sourcePath = argv[2];
    ptvr::writeVtu(mesh, argv[2]);
    std::fprintf(stderr, "ptvr_make_grid: wrote %zu tetrahedra, %zu vertices to %s\n",
                 mesh.cellCount(), mesh.vertexCount(), argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ptvr_make_grid: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
