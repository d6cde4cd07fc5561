// ptvr_make_series: a synthetic time series on a real mesh, for `ptvr play` tests and
// benchmarks: a pulse travelling along the mesh's longest axis over the mesh's own scalar,
//   field_k(v) = 0.5 * s(v) + 0.5 * exp(-((u(v) - c_k) / 0.15)^2),
// s = the source array mapped to [0,1], u = the position along the longest bounds axis
// mapped to [0,1], c_k = k / (steps - 1). Written as OUT/run_0000.vtu ... and OUT/run.pvd,
// or (--one-file) as one .vtu holding field_0 ... field_{N-1}.
//   ptvr_make_series meshes/post.vtk /tmp/series --steps 12
//   ptvr_make_series postxyz.bin /tmp/o2 --q postq.bin --array Density --steps 16
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/Error.h"
#include "io/MeshReader.h"
#include "io/MeshWriter.h"

namespace {

void usage() {
  std::fprintf(stderr,
               "usage: ptvr_make_series MESH OUT_DIR [--steps N] [--array NAME] [--q QFILE]\n"
               "                        [--prefix run] [--topology-change K] [--one-file]\n"
               "  Writes OUT_DIR/PREFIX_0000.vtu ... (array 'field', a pulse travelling along the\n"
               "  longest axis over the mesh's scalar) and OUT_DIR/PREFIX.pvd (times k/(N-1)).\n"
               "  --topology-change K: steps K.. drop the cells beyond 3/4 of the axis (a new\n"
               "  topology). --one-file: one file OUT_DIR/PREFIX.vtu with arrays field_0..field_N-1.\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> pos;
  int steps = 10;
  long topologyChange = -1;
  bool oneFile = false;
  std::string prefix = "run";
  ptvr::ReadOptions ro;
  std::string array;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "ptvr_make_series: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      usage();
      return 0;
    } else if (a == "--steps") {
      steps = std::atoi(value().c_str());
    } else if (a == "--array") {
      array = value();
    } else if (a == "--q") {
      ro.qFile = value();
    } else if (a == "--prefix") {
      prefix = value();
    } else if (a == "--topology-change") {
      topologyChange = std::atol(value().c_str());
    } else if (a == "--one-file") {
      oneFile = true;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "ptvr_make_series: unknown option '%s'\n", a.c_str());
      usage();
      return 2;
    } else {
      pos.push_back(a);
    }
  }
  if (pos.size() != 2 || steps < 1 || steps > 10000) {
    usage();
    return 2;
  }
  try {
    if (!array.empty()) ro.arrays = {array};
    ptvr::TetMesh mesh = ptvr::readMesh(pos[0], ro);
    const std::filesystem::path dir(pos[1]);
    std::filesystem::create_directories(dir);

    // s in [0,1] from the source array (0 without one); u along the longest axis.
    const std::size_t nv = mesh.vertexCount();
    std::vector<float> s(nv, 0.f), u(nv, 0.f);
    if (!mesh.arrays.empty()) {
      const std::size_t a = mesh.arrayIndex(array);
      const auto r = mesh.range(a);
      for (std::size_t v = 0; v < nv; ++v)
        s[v] = r.constant() ? 0.f : (mesh.arrays[a].values[v] - r.lo) / (r.hi - r.lo);
    }
    const ptvr::Bounds& b = mesh.bounds();
    const glm::dvec3 ext = b.hi - b.lo;
    const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : ext.y >= ext.z ? 1 : 2;
    for (std::size_t v = 0; v < nv; ++v)
      u[v] = float((mesh.worldPosition(std::uint32_t(v))[axis] - b.lo[axis]) / std::max(ext[axis], 1e-30));
    auto field = [&](int k) {
      const float c = steps > 1 ? float(k) / float(steps - 1) : 0.f;
      std::vector<float> f(nv);
      for (std::size_t v = 0; v < nv; ++v) {
        const float d = (u[v] - c) / 0.15f;
        f[v] = 0.5f * s[v] + 0.5f * std::exp(-d * d);
      }
      return f;
    };

    if (oneFile) {
      mesh.arrays.clear();
      for (int k = 0; k < steps; ++k) mesh.arrays.push_back({"field_" + std::to_string(k), field(k)});
      const std::string path = (dir / (prefix + ".vtu")).string();
      ptvr::writeVtu(mesh, path);
      std::fprintf(stderr, "ptvr_make_series: wrote %d arrays on %zu tetrahedra to %s\n", steps,
                   mesh.cellCount(), path.c_str());
      return 0;
    }

    ptvr::TetMesh cut = mesh;  // the other topology of --topology-change
    if (topologyChange >= 0) {
      cut.tets.erase(std::remove_if(cut.tets.begin(), cut.tets.end(),
                                    [&](const ptvr::Tet& t) {
                                      const float c = 0.25f * (u[t[0]] + u[t[1]] + u[t[2]] + u[t[3]]);
                                      return c > 0.75f;
                                    }),
                     cut.tets.end());
      cut.invalidate();
    }
    std::ofstream pvd(dir / (prefix + ".pvd"));
    pvd << "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           "  <Collection>\n";
    for (int k = 0; k < steps; ++k) {
      ptvr::TetMesh& m = topologyChange >= 0 && k >= topologyChange ? cut : mesh;
      m.arrays.assign(1, {"field", field(k)});
      char name[256];
      std::snprintf(name, sizeof name, "%s_%04d.vtu", prefix.c_str(), k);
      ptvr::writeVtu(m, (dir / name).string());
      pvd << "    <DataSet timestep=\"" << (steps > 1 ? double(k) / double(steps - 1) : 0.0)
          << "\" group=\"\" part=\"0\" file=\"" << name << "\"/>\n";
    }
    pvd << "  </Collection>\n</VTKFile>\n";
    pvd.close();
    if (!pvd) throw ptvr::Error("cannot write " + (dir / (prefix + ".pvd")).string());
    std::fprintf(stderr, "ptvr_make_series: wrote %d steps (%zu tetrahedra, %zu vertices) and %s.pvd to %s\n",
                 steps, mesh.cellCount(), nv, prefix.c_str(), dir.string().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ptvr_make_series: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
