// `ptvr bench`: error against run time. Every scene of a scene file in every mode
// (renderer × sorter × renderer parameter), against the exact reference (cached); a table
// on stdout, progress on stderr, CSV + JSON + a plot in the output folder. Scenes with a
// "series" are playback scenarios (play/Player.h, with and without prefetch).
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "bench/BenchRunner.h"
#include "cli/Options.h"
#include "bench/Defaults.h"
#include "bench/Modes.h"
#include "bench/Results.h"
#include "bench/SceneFile.h"
#include "cli/Commands.h"
#include "core/Error.h"
#ifdef PTVR_WITH_MPI
#include "cli/CompositeOption.h"
#include "mpi/RankRenderer.h"
#endif

namespace ptvr::cli {

namespace {

struct BenchOptions {
  std::string sceneFile = bench::defaultSceneFile();
  std::string shared = bench::defaultSharedDir();
  std::string modes, scenes;
  std::string outDir = "bench-out";
  int frames = 3;
  std::string backend = "egl";
  int threads = 0;
  bool saveImages = false, listModes = false, noPlot = false, timingOnly = false;
  std::shared_ptr<std::string> composite = std::make_shared<std::string>("auto");  // under mpirun
  bricks::BudgetOptions bricks;  // every mode, unless a scene sizes its own
};

// Single-quotes `s` for the shell.
std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The first Python that has matplotlib: `python3` on the PATH, else the system one
// (a pyenv or venv python3 on the PATH often lacks Debian's python3-matplotlib).
std::string pythonWithMatplotlib() {
  for (const char* python : {"python3", "/usr/bin/python3"}) {
    const std::string probe = std::string(python) + " -c 'import matplotlib' >/dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return python;
  }
  return "";
}

void makePlot(const std::string& json, const std::string& png, bool noPlot) {
  const std::string script = bench::plotScript();
  const std::string python = noPlot ? std::string() : pythonWithMatplotlib();
  const std::string command = (python.empty() ? std::string("python3") : python) + " " +
                              shellQuote(script) + " " + shellQuote(json) + " -o " +
                              shellQuote(png);
  if (noPlot) {
    std::cerr << "ptvr bench: plot with: " << command << "\n";
    return;
  }
  if (python.empty() || !std::filesystem::exists(script)) {
    std::cerr << "ptvr bench: no python3 with matplotlib (apt-get install python3-matplotlib) or no "
              << script << "; plot later with: " << command << "\n";
    return;
  }
  if (std::system((command + " >/dev/null").c_str()) == 0)
    std::cerr << "ptvr bench: plot written to " << png << "\n";
  else
    std::cerr << "ptvr bench: the plot script failed; run it by hand: " << command << "\n";
}

// The command line that reproduces this run, for results.json.
std::string commandLine(const BenchOptions& o) {
  std::string c = "ptvr bench " + shellQuote(o.sceneFile) + " --shared " + shellQuote(o.shared) +
                  " --frames " + std::to_string(o.frames) + " -o " + shellQuote(o.outDir) +
                  " --backend " + o.backend;
  if (!o.modes.empty()) c += " --modes " + shellQuote(o.modes);
  if (!o.scenes.empty()) c += " --scenes " + shellQuote(o.scenes);
  if (o.threads != 0) c += " --threads " + std::to_string(o.threads);
  return c;
}

}  // namespace

Run addBenchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "bench", "Measure every mode (renderer x sorter x renderer parameter) on a suite of "
               "scenes: time per phase and image error against the exact reference");
  auto o = std::make_shared<BenchOptions>();
  cmd->add_option("scenes-file", o->sceneFile, "Scene file (JSON; see src/bench/SceneFile.h)")
      ->capture_default_str();
  cmd->add_option("--shared", o->shared, "Folder that ${shared} in the scene file stands for")
      ->capture_default_str();
  cmd->add_option("--modes", o->modes,
                  "Comma-separated globs over mode names (e.g. 'hapt/radix/*'); 'reference' "
                  "adds the reference itself as a check, 'default' the mode a plain `ptvr render` "
                  "draws with on this GL device (default: all modes)");
  cmd->add_option("--scenes", o->scenes, "Comma-separated globs over scene names (default: all)");
  cmd->add_option("--frames", o->frames,
                  "Frames per mode; the first is the warm-up (a playback scene plays its series once)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("-o,--output", o->outDir, "Output folder (results.csv, results.json, "
                                            "error_vs_time.png, cache/)")
      ->capture_default_str();
  cmd->add_option("--backend", o->backend, "Headless GL backend: egl or osmesa")->capture_default_str();
  cmd->add_option("--threads", o->threads, "CPU threads (0 = all cores)")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--save-images", o->saveImages, "Write the last frame of each mode as PNG under images/");
  cmd->add_flag("--timing-only", o->timingOnly,
                "Times only: no reference, no error and no violation count (huge meshes; tools/gpu-bench.sh)");
  cmd->add_flag("--list-modes", o->listModes, "List the modes and scenes, then exit");
  cmd->add_flag("--no-plot", o->noPlot, "Do not run tools/plot_bench.py");
  addBrickOptions(*cmd, o->bricks);
#ifdef PTVR_WITH_MPI
  addCompositeOption(cmd, *o->composite, "every mode drawn across the ranks; rank 0 renders the references and writes");
#endif
  return [cmd, o]() -> int {
    if (!*cmd) return -1;
    RendererOptions base;
    base.backend = o->backend;
    base.threads = o->threads;
    base.bricks = o->bricks;
    const auto modes = bench::selectModes(o->modes, base);
    std::vector<bench::BenchScene> scenes;
    for (auto& s : bench::readSceneFile(o->sceneFile, o->shared))
      if (bench::matchesPattern(s.name, o->scenes)) scenes.push_back(std::move(s));
    if (scenes.empty()) throw Error("--scenes: '" + o->scenes + "' matches no scene in " + o->sceneFile);
    if (o->listModes) {
      std::cout << "modes:\n";
      for (const auto& m : modes) std::cout << "  " << m.name << "\n";
      std::cout << "scenes (" << o->sceneFile << "):\n";
      for (const auto& s : scenes) {
        const auto missing = bench::missingFiles(s);
        std::cout << "  " << s.name << "  "
                  << (s.isPlayback() ? "series " + s.series : s.view.mesh.path)
                  << (s.modes.empty() ? "" : "  (modes " + s.modes + ")")
                  << (missing.empty() ? "" : "  (missing: skipped)") << "\n";
      }
      return 0;
    }
    std::filesystem::create_directories(o->outDir);
    bench::BenchConfig config;
    config.frames = o->frames;
    config.outDir = o->outDir;
    config.referenceOptions.threads = o->threads;
    config.saveImages = o->saveImages;
    config.timingOnly = o->timingOnly;
    bool rank0 = true;
#ifdef PTVR_WITH_MPI
    // Under mpirun every rank runs every mode across the ranks; rank 0 alone renders the
    // references, writes and prints.
    if (const mpi::MpiSession* session = mpi::MpiSession::current()) {
      const std::string composite = *o->composite;
      config.makeRenderer = [session, composite](const std::string& name, const RendererOptions& ro) {
        return mpi::makeRankRenderer(*session, name, ro, composite);
      };
      config.agreeOnStep = [session](const std::string& error) { return session->agreeOnError(error); };
      rank0 = session->rank() == 0;
      if (!rank0) {
        config.timingOnly = true;
        config.saveImages = false;
        config.writesFiles = false;
      }
    }
#endif
    std::ostringstream quiet;
    bench::BenchReport report = bench::runBench(scenes, modes, config, rank0 ? static_cast<std::ostream&>(std::cout) : quiet,
                                                rank0 ? static_cast<std::ostream&>(std::cerr) : quiet);
    if (!rank0) return 0;
    report.command = commandLine(*o);
    const auto dir = std::filesystem::path(o->outDir);
    const std::string csv = (dir / "results.csv").string(), json = (dir / "results.json").string();
    bench::writeTextFile(csv, bench::resultsCsv(report));
    bench::writeTextFile(json, bench::resultsJson(report));
    std::cerr << "ptvr bench: wrote " << csv << " and " << json << "\n";
    for (const auto& s : report.skipped) std::cerr << "ptvr bench: skipped " << s << "\n";
    makePlot(json, (dir / "error_vs_time.png").string(), o->noPlot);
    return 0;
  };
}

}  // namespace ptvr::cli
