#pragma once
// The test series of io/Series (tests/io/SeriesTest.cpp) and of playback (tests/play):
// small .vtu steps and their .pvd written into a scratch folder.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/TetMesh.h"
#include "io/MeshWriter.h"
#include "sort/testing/SyntheticMeshes.h"

#include "../common/Scratch.h"

namespace ptvr::test {

inline std::string writeText(const std::filesystem::path& path, const std::string& text) {
  return writeFile(path, text);
}

// Step k of the test series: an n³ Kuhn grid (or, `cut`, the same grid without its cubes
// of i >= n-1: another topology) with scalar "wave" = a pulse at x = k.
inline TetMesh seriesMesh(int n, int k, bool cut = false) {
  TetMesh m = cut ? testing::kuhnGrid(n, n, n, 1.0, glm::dvec3(0.0), [n](int i, int, int) { return i < n - 1; })
                  : testing::kuhnGrid(n, n, n);
  m.arrays.clear();
  PointArray other{"other", std::vector<float>(m.vertexCount(), 0.25f)};
  PointArray wave{"wave", std::vector<float>(m.vertexCount())};
  for (std::size_t v = 0; v < m.vertexCount(); ++v) {
    const glm::dvec3 p = m.worldPosition(std::uint32_t(v));
    const double d = p.x - double(k);
    wave.values[v] = float(0.2 + 0.8 * std::exp(-d * d) * (0.5 + 0.5 * p.y / n));
  }
  m.arrays.push_back(std::move(other));
  m.arrays.push_back(std::move(wave));
  return m;
}

// Writes steps 0..count-1 as dir/step_0000.vtu ... (cut from `cutFrom` on, if >= 0) and
// dir/series.pvd; returns the .vtu paths.
inline std::vector<std::string> writeSeries(const std::filesystem::path& dir, int count, int n = 4,
                                            int cutFrom = -1) {
  std::vector<std::string> paths;
  std::string pvd = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (int k = 0; k < count; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "step_%04d.vtu", k);
    writeVtu(seriesMesh(n, k, cutFrom >= 0 && k >= cutFrom), (dir / name).string());
    paths.push_back((dir / name).string());
    pvd += "  <DataSet timestep=\"" + std::to_string(0.5 * k) + "\" file=\"" + name + "\"/>\n";
  }
  pvd += "</Collection>\n</VTKFile>\n";
  writeText(dir / "series.pvd", pvd);
  return paths;
}

}  // namespace ptvr::test
