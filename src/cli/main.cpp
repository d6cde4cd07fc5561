// ptvr: projected-tetrahedra volume renderer for unstructured tetrahedral meshes.
#include <iostream>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/Commands.h"
#include "core/Error.h"
#include "core/OutOfMemory.h"
#include "renderers/Builtin.h"
#include "sort/gl/GlSorters.h"
#ifdef PTVR_WITH_MPI
#include "mpi/MpiSession.h"
#endif

int main(int argc, char** argv) {
#ifdef PTVR_WITH_MPI
  // Under mpirun, every rank runs this main; MPI starts only then (mpi/MpiSession.h).
  std::unique_ptr<ptvr::mpi::MpiSession> mpi;
  if (ptvr::mpi::launchedByMpirun()) {
    mpi = std::make_unique<ptvr::mpi::MpiSession>(&argc, &argv);
    std::string line;
    for (int i = 1; i < argc; ++i) line += std::string(argv[i]) + '\0';
    try {
      mpi->requireSame("command line", line);
    } catch (const ptvr::Error& e) {
      if (mpi->rank() == 0) std::cerr << "ptvr: error: " << e.what() << "\n";
      return 1;
    }
  }
#endif
  const auto quiet = [&] {
#ifdef PTVR_WITH_MPI
    return mpi && mpi->rank() != 0;
#else
    return false;
#endif
  };
  ptvr::registerBuiltinRenderers();
  ptvr::registerGlSorters();  // bitonic joins the CPU sorters: --sorter, --help, bench modes
  CLI::App app{"ptvr: volume rendering of unstructured tetrahedral meshes "
               "(projected tetrahedra, headless through EGL or OSMesa)"};
  app.set_version_flag("--version", "ptvr 0.1.0");
  app.require_subcommand(1);
  app.fallthrough(false);
  std::vector<ptvr::cli::Run> commands = {
      ptvr::cli::addInfoCommand(app),
      ptvr::cli::addRenderCommand(app),
      ptvr::cli::addConvertCommand(app),
      ptvr::cli::addCompareCommand(app),
      ptvr::cli::addBenchCommand(app),
      ptvr::cli::addPlayCommand(app),
#ifdef PTVR_WITH_VIEWER
      ptvr::cli::addViewCommand(app),
#endif
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const ptvr::Error& e) {
    std::cerr << "ptvr: error: " << e.what() << "\n";
    return 1;
  }
#ifdef PTVR_WITH_MPI
  // Only render, play and bench run as many ranks; anything else would run N times over the same files.
  if (mpi && mpi->size() > 1 && !app.got_subcommand("render") && !app.got_subcommand("play") &&
      !app.got_subcommand("bench")) {
    if (mpi->rank() == 0)
      std::cerr << "ptvr: error: under mpirun only `ptvr render`, `ptvr play` and `ptvr bench` run (sort-last over the ranks); run "
                << app.get_subcommands().front()->get_name() << " as one process\n";
    return 1;
  }
#endif
  try {
    for (auto& run : commands) {
      const int rc = run();
      if (rc >= 0) return rc;
    }
  } catch (const ptvr::Error& e) {
    // Under mpirun every rank has the same error (agreed, or from the same arguments):
    // rank 0 says it.
    if (quiet()) return 1;
    std::cerr << "ptvr: error: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "ptvr: error: " << ptvr::outOfMemoryMessage() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "ptvr: internal error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
