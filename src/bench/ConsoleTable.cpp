#include "bench/ConsoleTable.h"

#include <cstdio>
#include <utility>
#include <vector>

#include "render/Counters.h"

namespace ptvr::bench {

namespace {

// A counter of the last frame, or -1 when the renderer does not set it.
double counter(const std::vector<std::pair<std::string, double>>& counters, const std::string& n) {
  for (const auto& [k, v] : counters)
    if (k == n) return v;
  return -1;
}

}  // namespace

// One formatted line of the stdout table.
void printRow(std::ostream& os, const ModeResult& r) {
  char buf[512];
  if (r.status != "ok" && r.status != "cached") {
    std::snprintf(buf, sizeof buf, "  %-42s FAILED: %s\n", r.mode.c_str(), r.status.c_str());
    os << buf;
    return;
  }
  // The bench's own count (ModeResult::benchViolations), the one source of this column;
  // no renderer counts violations (it would cost a check per frame).
  char viol[32] = "-";
  if (r.benchViolations >= 0) std::snprintf(viol, sizeof viol, "%.0f", r.benchViolations);
  if (r.isReference && r.timedFrames == 0) {
    std::snprintf(buf, sizeof buf, "  %-42s %10.1f  (from the cache: its time when made)\n",
                  "= reference", r.warmupSeconds * 1e3);
    os << buf;
    return;
  }
  const std::string name = r.isReference ? "= reference" : r.mode;
  // Cells the last frame drew (renderers that cull say so; "-" for the others).
  const double drawnCells = counter(r.counters, counter::kCellsDrawn);
  char drawn[32] = "-";
  if (drawnCells >= 0) std::snprintf(drawn, sizeof drawn, "%.0f", drawnCells);
  // The error columns: measured against the reference, or "-" where none was (--timing-only).
  char errors[64];
  if (r.hasError || r.isReference)
    std::snprintf(errors, sizeof errors, "%10.3g %7.1f %9.3g %7.2f%%", r.error.rmse, r.error.psnr, r.error.maxAbs,
                  100 * r.error.fractionOver1_255);
  else
    std::snprintf(errors, sizeof errors, "%10s %7s %9s %8s", "-", "-", "-", "-");
  std::snprintf(buf, sizeof buf, "  %-42s %10.1f %9.1f %9.1f %10.1f %s %8s %9s %8.0f\n", name.c_str(),
                r.total.median * 1e3, r.total.min * 1e3, r.total.max * 1e3, r.warmupSeconds * 1e3, errors, viol,
                drawn, r.peakRssMiB);
  os << buf;
  // Ray casters (raycast) say how their rays walked: no sort, so these stand where the
  // violations stand for the projected renderers.
  const double stepsPerRay = counter(r.counters, counter::kStepsPerRay);
  if (stepsPerRay >= 0) {
    std::snprintf(buf, sizeof buf,
                  "    walk: %.1f steps per ray (%.0f through transparent cells), %.0f boundary "
                  "re-entries, %.0f of %.0f rays terminated early\n",
                  stepsPerRay, counter(r.counters, counter::kTransparentSteps),
                  counter(r.counters, counter::kBoundaryReentries),
                  counter(r.counters, counter::kTerminatedRays), counter(r.counters, counter::kRays));
    os << buf;
  }
}

void printHeader(std::ostream& os) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "  %-42s %10s %9s %9s %10s %10s %7s %9s %8s %8s %9s %8s\n", "mode",
                "median ms", "min ms", "max ms", "warm-up ms", "rmse", "psnr dB", "max abs",
                ">1/255", "viol.", "drawn", "rss MiB");
  os << buf;
}

void printSceneLine(std::ostream& table, const SceneResult& sr, const std::string& what) {
  table << "\nscene " << sr.name << ": " << sr.cells << " tets, array '" << sr.array << "', "
        << sr.width << "x" << sr.height;
  if (!sr.iso.empty()) table << ", iso " << sr.iso << (sr.volume ? "" : " (volume off)");
  table << ", " << what << "\n";
}

void printPlaybackHeader(std::ostream& os) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "  %-64s %8s %8s %8s %8s %8s %8s %8s %9s %8s %8s %7s %9s %9s\n",
                "mode (means per frame after the first, ms)", "io wait", "decode", "upload", "sort",
                "draw", "other", "write", "frame", "play/s", "static/s", "ratio", "rmse", "max abs");
  os << buf;
}

void printPlaybackRow(std::ostream& os, const ModeResult& r) {
  char buf[512];
  if (!r.playback) {
    std::snprintf(buf, sizeof buf, "  %-64s FAILED: %s\n", r.mode.c_str(), r.status.c_str());
    os << buf;
    return;
  }
  const PlaybackResult& p = *r.playback;
  char err[64] = "       -         -";
  if (r.hasError) std::snprintf(err, sizeof err, "%9.3g %9.3g", r.error.rmse, r.error.maxAbs);
  std::snprintf(buf, sizeof buf,
                "  %-64s %8.1f %8.1f %8.1f %8.1f %8.1f %8.1f %8.1f %9.1f %8.2f %8.2f %6.0f%% %s\n",
                r.mode.c_str(), p.ioWait * 1e3, p.decode * 1e3, p.upload * 1e3, p.sort * 1e3,
                p.draw * 1e3, p.other * 1e3, p.write * 1e3, p.frame * 1e3, p.steadyRate,
                p.staticRate, 100 * p.playbackOverStatic(), err);
  os << buf;
  if (r.status != "ok") os << "    note: " << r.status << "\n";
}

}  // namespace ptvr::bench
