// ptvr play SERIES -o frames/%04d.png: headless playback of a time series (io/Series.h,
// play/Player.h), with the per-phase table and the playback rate against the static
// rendering rate of one step (--stats).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <future>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <unistd.h>

#include "cli/Commands.h"
#include "cli/Options.h"
#include "core/Error.h"
#include "image/ImageIO.h"
#include "io/Series.h"
#include "play/Player.h"
#include "play/RangeScan.h"
#ifdef PTVR_WITH_MPI
#include "cli/CompositeOption.h"
#include "mpi/RankRenderer.h"
#endif

namespace ptvr::cli {

namespace {

struct PlayOptions {
  std::string output;
  std::size_t every = 1;
  std::string range;
  std::size_t prefetch = 2;
  std::string onError = "skip";
  std::string tfRange = "first";
  std::string writer = "on";
  int staticFrames = 3;
};

// "a:b" (inclusive; either end may be left out) over steps 0..count-1.
std::pair<std::size_t, std::size_t> parseRange(const std::string& text, std::size_t count) {
  std::size_t lo = 0, hi = count - 1;
  if (text.empty()) return {lo, hi};
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos)
    throw Error("--range: '" + text + "' is not a:b (steps a to b, inclusive; a or b may be left out)");
  auto number = [&](const std::string& part, std::size_t fallback) -> std::size_t {
    if (part.empty()) return fallback;
    std::size_t used = 0;
    long long v = -1;
    try {
      v = std::stoll(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != part.size() || v < 0)
      throw Error("--range: '" + text + "': '" + part + "' is not a step number (0-based)");
    return std::size_t(v);
  };
  lo = number(text.substr(0, colon), 0);
  hi = number(text.substr(colon + 1), count - 1);
  if (lo > hi) throw Error("--range: '" + text + "': the first step comes after the last");
  if (lo >= count)
    throw Error("--range: '" + text + "': the series has " + std::to_string(count) + " steps (0.." +
                std::to_string(count - 1) + ")");
  return {lo, std::min(hi, count - 1)};
}


std::string byteSize(double bytes) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(1);
  if (bytes >= 1024.0 * 1024.0) os << bytes / (1024.0 * 1024.0) << " MiB";
  else os << bytes / 1024.0 << " KiB";
  return os.str();
}

void printTable(std::ostream& os, const PlayReport& report, const Series& series) {
  os << std::fixed << std::setprecision(1);
  os << "  step        time  io wait   decode   upload     sort     draw    other    write    frame   (ms)\n";
  auto row = [&](const std::string& label, const std::string& time, const FrameTimes& t, double loop,
                 const std::string& note) {
    os << "  " << std::left << std::setw(6) << label << std::right << std::setw(10) << time;
    for (double v : {t.ioWait, t.decode, t.upload, t.sort, t.draw, t.other, t.write, loop})
      os << std::setw(9) << v * 1e3;
    if (!note.empty()) os << "   " << note;
    os << "\n";
  };
  std::size_t n = 0;
  double loops = 0;
  for (const auto& f : report.frames) {
    std::ostringstream time;
    time << std::setprecision(4) << std::defaultfloat << series.step(f.step).time;
    std::string note = !f.error.empty() ? "FAILED" : f.topologyChange ? "topology changed" : "";
    if (f.rendered && !f.written && f.error.empty()) note = "not written";
    row(std::to_string(f.step), time.str(), f.t, f.t.ioWait + f.t.render, note);
    if (f.rendered) {
      ++n;
      loops += f.t.ioWait + f.t.render;
    }
  }
  const FrameTimes total = report.totals();
  row("total", "", total, loops, std::to_string(n) + " frames rendered");
  if (n > 0) {
    FrameTimes mean = total;
    for (double* v : {&mean.ioWait, &mean.decode, &mean.upload, &mean.sort, &mean.draw, &mean.other,
                      &mean.write, &mean.render})
      *v /= double(n);
    row("mean", "", mean, loops / double(n), "");
  }
  os.unsetf(std::ios::floatfield);
}

}  // namespace

Run addPlayCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "play",
      "Play a time series to numbered images: a .pvd collection, numbered files (run_%04d.vtu or "
      "run_0000.vtu), or one file with an array per step (--array 'temp_*'). Steps are decoded "
      "ahead on a reader thread; when the mesh stays the same only the scalars are uploaded");
  auto view = std::make_shared<scene::ViewOptions>();
  auto opt = std::make_shared<PlayOptions>();
  addViewOptions(*cmd, *view);
  // The positional argument addMeshOptions named "mesh" is the series here.
  if (auto* mesh = cmd->get_option_no_throw("mesh"))
    mesh->description(std::string("The series: ") + kSeriesForms);
  if (auto* array = cmd->get_option_no_throw("--array"))
    array->description("Point array to map (default: the first); a glob (temp_*, t?, [ab]*, "
                       "[[:digit:]]*; \\* for a literal *; as bench --modes) picks one array per step "
                       "from one file, in natural order (temp_2 before temp_10)");
  if (auto* ts = cmd->get_option_no_throw("--time-step"))
    ts->description("Not for play (refused unless 0): play chooses steps with --range and --every");
  if (auto* stats = cmd->get_option_no_throw("--stats"))
    stats->description("Print the per-frame phase table (io wait, decode, upload, sort, draw, other, "
                       "write), the prefetch memory, and the playback rate against the static rate of "
                       "one step (see --static-frames)");
  const char* g = "Playback";
  cmd->add_option("-o,--output", opt->output,
                  "Frame images, a printf pattern with one integer conversion: frames/%04d.png; the "
                  "number is the step's position in the series (0-based). .png or .exr, written "
                  "atomically; the folder is created")
      ->required()->group(g);
  cmd->add_option("--every", opt->every, "Play every K-th step of the range")
      ->check(CLI::PositiveNumber)->capture_default_str()->group(g);
  cmd->add_option("--range", opt->range, "a:b: play steps a to b (0-based, inclusive; a or b may be left out)")
      ->group(g);
  cmd->add_option("--prefetch", opt->prefetch,
                  "Steps decoded ahead on a reader thread (memory: up to N+1 steps); 0 reads each "
                  "step when it is needed")
      ->capture_default_str()->group(g);
  cmd->add_option("--on-error", opt->onError,
                  "A step that is missing or cannot be read (or a frame that cannot be written): skip "
                  "it and carry on (exit 0 unless nothing was written), or stop there (exit 1); "
                  "the frames before it are written either way")
      ->check(CLI::IsMember({"skip", "stop"}))->capture_default_str()->group(g);
  cmd->add_option("--tf-range", opt->tfRange,
                  "Transfer-function range over the series: first (fitted to the first step that "
                  "loads, as `render` fits that step), fixed (the TF file's own range or "
                  "--scalar-range; a shipped preset needs --scalar-range), global (min..max over "
                  "the played steps, scanned once in the background, progress on stderr)")
      ->check(CLI::IsMember({"fixed", "first", "global"}))->capture_default_str()->group(g);
  cmd->add_option("--writer", opt->writer, "on: write frames on a thread of their own; off: in the render loop")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str()->group(g);
  cmd->add_option("--static-frames", opt->staticFrames,
                  "With --stats: render the last step this many times more, to compare the "
                  "playback rate with the rate of rendering one static step (0: do not)")
      ->check(CLI::NonNegativeNumber)->capture_default_str()->group(g);

  auto composite = std::make_shared<std::string>("auto");
#ifdef PTVR_WITH_MPI
  addCompositeOption(cmd, *composite, "");
#endif
  return [cmd, view, opt, composite]() -> int {
    if (!*cmd) return -1;
    if (view->mesh.timeStep != 0)
      throw Error("--time-step: ptvr play plays the steps of the series; select them with --range");
    const bool tty = isatty(STDERR_FILENO);

    bool rank0 = true;  // under mpirun only rank 0 writes frames and speaks
#ifdef PTVR_WITH_MPI
    if (const mpi::MpiSession* session = mpi::MpiSession::current()) rank0 = session->rank() == 0;
#endif
    const Series series = Series::open(view->mesh.path, scene::seriesOptions(view->mesh));
    if (rank0)
      for (const auto& n : series.notes()) std::cerr << "ptvr play: note: " << n << "\n";

    const auto [lo, hi] = parseRange(opt->range, series.size());
    std::vector<std::size_t> steps;
    for (std::size_t k = lo; k <= hi; k += opt->every) steps.push_back(k);

    const auto pattern = parseNumberPattern(opt->output);
    if (!pattern && steps.size() > 1)
      throw Error("-o: '" + opt->output + "' has no integer conversion (%04d): " +
                  std::to_string(steps.size()) + " frames would overwrite each other");
    const std::filesystem::path outDir = std::filesystem::path(opt->output).parent_path();
    if (!outDir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(outDir, ec);
      if (ec) throw Error("-o: cannot create the folder '" + outDir.string() + "': " + ec.message());
    }

    // The scene of the base step: camera, TF, iso-surfaces, size. The base holds one array.
    scene::ViewOptions v = *view;
    v.mesh.array.clear();
    Scene scene = scene::makeScene(series.base(), v);
    scene::checkTfRange(opt->tfRange, view->tf);
    const glm::vec3 background(scene::parseBackground(view->background));

    std::future<RangeScan> scan;
    if (opt->tfRange == "global")
      scan = std::async(std::launch::async, [&series, steps, tty] {
        return scanSeriesRange(series, steps, [tty](std::size_t done, std::size_t total) {
          if (tty || done == total || done % std::max<std::size_t>(1, total / 10) == 0)
            std::cerr << "ptvr play: --tf-range global: scanned " << done << "/" << total << " steps"
                      << (tty && done < total ? "\r" : "\n") << std::flush;
        });
      });

    scene::resolveRenderer(*view);
    if (!view->rendererChoice.empty() && rank0)
      std::cerr << "ptvr play: renderer " << view->renderer << " (--renderer auto: " << view->rendererChoice << ")\n";
    RendererOptions ro = scene::makeRendererOptions(*view);
    std::unique_ptr<Renderer> renderer;
    std::function<std::string(const std::string&)> agree;  // under mpirun: the ranks agree on each step
#ifdef PTVR_WITH_MPI
    // Under mpirun every rank plays the same steps: each draws its bricks of each step,
    // IceT composites, rank 0 writes the frames (mpi/RankRenderer.h).
    if (const mpi::MpiSession* session = mpi::MpiSession::current()) {
      renderer = mpi::makeRankRenderer(*session, view->renderer, ro, *composite);
      agree = [session](const std::string& error) { return session->agreeOnError(error); };
    }
#endif
    if (!renderer) renderer = RendererRegistry::instance().create(view->renderer, ro);

    PlayerConfig config;
    config.prefetch = opt->prefetch;
    config.onError = opt->onError == "stop" ? OnError::Stop : OnError::Skip;
    config.writerThread = opt->writer == "on";
    config.agreeOnStep = agree;
    if (scan.valid())
      config.beforeFirstFrame = [&scan](Scene& s) {
        const RangeScan r = scan.get();
        for (const auto& e : r.errors) std::cerr << "ptvr play: --tf-range global: skipped " << e << "\n";
        if (r.scanned == 0) throw Error("--tf-range global: no step could be read");
        s.tf.rescale(r.range.lo, r.range.hi);
        std::cerr << "ptvr play: --tf-range global: [" << r.range.lo << ", " << r.range.hi << "] over "
                  << r.scanned << " steps (" << std::fixed << std::setprecision(2) << r.seconds << " s)\n"
                  << std::defaultfloat;
      };
    Player player(series, *renderer, scene, config);

    const std::string out = opt->output;
    FrameSink sink = [&pattern, out, background, rank0](const FrameRecord& f, const ImageRGBA& image) {
      if (rank0) writeImage(image, pattern ? pattern->format((long long)f.step) : out, background);
    };
    std::size_t done = 0;
    FrameObserver observer = [&](const FrameRecord& f) {
      ++done;
      if (!rank0) return;
      if (!f.error.empty())
        std::cerr << (tty ? "\n" : "") << "ptvr play: step " << f.step << " "
                  << (config.onError == OnError::Stop ? "stopped the playback" : "skipped") << ": " << f.error
                  << "\n";
      if (!f.note.empty()) std::cerr << (tty ? "\n" : "") << "ptvr play: step " << f.step << ": " << f.note << "\n";
      if (tty) std::cerr << "ptvr play: frame " << done << "/" << steps.size() << "\r" << std::flush;
    };
    const PlayReport report = player.play(steps, sink, observer);
    if (!rank0) {
      if (view->stats && opt->staticFrames > 0 && report.rendered() > 0) (void)player.staticFrameSeconds(opt->staticFrames);
      return report.stopped ? 1 : 0;
    }
    if (tty) std::cerr << "\n";
    for (const auto& f : report.frames)
      if (f.rendered && !f.written)
        std::cerr << "ptvr play: step " << f.step << ": frame not written: " << f.error << "\n";

    if (view->stats) {
      std::ostream& os = std::cerr;
      const auto& s = player.scene();
      os << "play: " << series.kindName() << " " << series.spec() << ", " << steps.size() << " of "
         << series.size() << " steps; renderer " << view->renderer << ", " << s.width << "x" << s.height
         << ", " << s.mesh->cellCount() << " cells, tf [" << s.tf.lo() << ", " << s.tf.hi() << "]\n";
      os << "  prefetch " << report.prefetchDepth << ": at most " << report.peakPrefetchSteps
         << " steps queued, peak held " << byteSize(double(report.peakPrefetchBytes)) << "; writer thread "
         << opt->writer << "; topology changes: " << report.topologyChanges << "\n";
      printTable(os, report, series);
      const double wallRate = report.wallSeconds > 0 ? double(report.rendered()) / report.wallSeconds : 0;
      os << std::fixed << std::setprecision(2);
      os << "  playback: " << report.rendered() << " frames in " << report.wallSeconds << " s wall = " << wallRate
         << " frames/s; steady (after the first frame) " << report.steadyRate() << " frames/s\n";
      if (opt->staticFrames > 0 && report.rendered() > 0) {
        const double st = player.staticFrameSeconds(opt->staticFrames);
        const double staticRate = st > 0 ? 1.0 / st : 0;
        os << "  static: step " << report.frames.back().step << " rendered " << opt->staticFrames
           << " times (scalars re-uploaded, no I/O, no write): median " << st * 1e3 << " ms = " << staticRate
           << " frames/s\n";
        if (staticRate > 0 && report.steadyRate() > 0)
          os << "  playback / static: " << 100.0 * report.steadyRate() / staticRate << " % (steady rate)\n";
      }
      os.unsetf(std::ios::floatfield);
    }
    std::cerr << "ptvr play: wrote " << report.written() << " of " << steps.size() << " frames ("
              << opt->output << ")";
    if (report.failed() > 0) std::cerr << "; " << report.failed() << " failed";
    if (report.stopped) std::cerr << "; stopped at the first failure (--on-error stop)";
    std::cerr << "\n";
    if (report.stopped) return 1;
    return report.written() > 0 ? 0 : 1;
  };
}

}  // namespace ptvr::cli
