#include "bench/Results.h"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/Error.h"

namespace ptvr::bench {

namespace {

std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// CSV field quoting (RFC 4180): quote when it holds a comma, quote or newline.
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string column(std::string name) {
  for (auto& c : name)
    if (c == ' ' || c == ',' || c == '-') c = '_';
  return name;
}

const PhaseSummary* findPhase(const ModeResult& r, const std::string& name) {
  for (const auto& p : r.phases)
    if (p.name == name) return &p;
  return nullptr;
}

const double* findCounter(const ModeResult& r, const std::string& name) {
  for (const auto& [k, v] : r.counters)
    if (k == name) return &v;
  return nullptr;
}

std::string paramsText(const std::map<std::string, std::string>& params) {
  std::string s;
  for (const auto& [k, v] : params) s += (s.empty() ? "" : ";") + k + "=" + v;
  return s;
}

nlohmann::json summaryJson(const Summary& s) {
  return {{"median_ms", s.median * 1e3}, {"min_ms", s.min * 1e3}, {"max_ms", s.max * 1e3},
          {"sum_ms", s.sum * 1e3}, {"frames", s.count}};
}

// JSON has no infinity: PSNR of identical images is written as null.
nlohmann::json finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

// The playback columns, appended after the others only when a row has them, so files
// without playback keep their columns (issue #8); times in ms, rates in frames/s.
const char* const kPlaybackColumns =
    ",play_prefetch,play_steps,play_rendered,play_failed,play_topology_changes,"
    "play_mean_io_wait_ms,play_mean_decode_ms,play_mean_upload_ms,play_mean_sort_ms,"
    "play_mean_draw_ms,play_mean_other_ms,play_mean_write_ms,play_mean_frame_ms,play_wall_ms,"
    "play_rate_fps,play_wall_rate_fps,static_frame_ms,static_rate_fps,play_over_static,"
    "play_peak_prefetch_mib";

std::string playbackFields(const std::optional<PlaybackResult>& p) {
  if (!p) return std::string(std::count(kPlaybackColumns, kPlaybackColumns + std::strlen(kPlaybackColumns), ','), ',');
  std::string out = "," + std::to_string(p->prefetch) + "," + std::to_string(p->steps) + "," +
                    std::to_string(p->rendered) + "," + std::to_string(p->failed) + "," +
                    std::to_string(p->topologyChanges);
  for (double v : {p->ioWait, p->decode, p->upload, p->sort, p->draw, p->other, p->write, p->frame,
                   p->wallSeconds})
    out += "," + num(v * 1e3);
  out += "," + num(p->steadyRate) + "," + num(p->wallRate) + ",";
  if (p->staticRate > 0) out += num(p->staticSeconds * 1e3);
  out += ",";
  if (p->staticRate > 0) out += num(p->staticRate) + "," + num(p->playbackOverStatic());
  else out += ",";
  out += "," + num(p->peakPrefetchMiB);
  return out;
}

nlohmann::json playbackJson(const PlaybackResult& p) {
  return {{"prefetch", p.prefetch},
          {"steps", p.steps},
          {"rendered", p.rendered},
          {"failed", p.failed},
          {"topology_changes", p.topologyChanges},
          {"mean_ms", {{"io wait", p.ioWait * 1e3}, {"decode", p.decode * 1e3},
                       {"upload", p.upload * 1e3}, {"sort", p.sort * 1e3}, {"draw", p.draw * 1e3},
                       {"other", p.other * 1e3}, {"write", p.write * 1e3}, {"frame", p.frame * 1e3}}},
          {"wall_ms", p.wallSeconds * 1e3},
          {"rate_fps", p.steadyRate},
          {"wall_rate_fps", p.wallRate},
          {"static_frame_ms", p.staticRate > 0 ? nlohmann::json(p.staticSeconds * 1e3) : nlohmann::json()},
          {"static_rate_fps", p.staticRate > 0 ? nlohmann::json(p.staticRate) : nlohmann::json()},
          {"play_over_static", p.staticRate > 0 ? nlohmann::json(p.playbackOverStatic()) : nlohmann::json()},
          {"peak_prefetch_mib", p.peakPrefetchMiB}};
}

}  // namespace

std::string resultsCsv(const BenchReport& report) {
  std::vector<std::string> phases, counters;
  std::set<std::string> seenP, seenC;
  for (const auto& s : report.scenes)
    for (const auto& r : s.modes) {
      for (const auto& p : r.phases)
        if (seenP.insert(p.name).second) phases.push_back(p.name);
      for (const auto& c : r.counters)
        if (seenC.insert(c.first).second) counters.push_back(c.first);
    }
  std::string out =
      "scene,mode,is_reference,renderer,sorter,params,status,cells,width,height,timed_frames,warmup_ms,"
      "total_median_ms,total_min_ms,total_max_ms,total_sum_ms";
  for (const auto& p : phases) {
    const std::string c = column(p);
    out += "," + c + "_median_ms," + c + "_min_ms," + c + "_max_ms," + c + "_sum_ms";
  }
  out += ",rmse,psnr_db,max_abs,fraction_over_1_255,bench_visibility_violations,peak_rss_mib";
  for (const auto& c : counters) out += "," + column(c);
  bool anyPlayback = false;
  for (const auto& s : report.scenes)
    for (const auto& r : s.modes) anyPlayback = anyPlayback || r.playback.has_value();
  out += ",image_hash,same_image_as,reference_hash";
  if (anyPlayback) out += kPlaybackColumns;
  out += "\n";
  for (const auto& s : report.scenes)
    for (const auto& r : s.modes) {
      out += field(s.name) + "," + field(r.mode) + "," + (r.isReference ? "1" : "0") + "," +
             field(r.renderer) + "," +
             field(r.sorter) + "," + field(paramsText(r.params)) + "," + field(r.status) + "," +
             std::to_string(s.cells) + "," + std::to_string(s.width) + "," +
             std::to_string(s.height) + "," + std::to_string(r.timedFrames) + "," +
             num(r.warmupSeconds * 1e3);
      const bool timed = r.timedFrames > 0;
      for (double v : {r.total.median, r.total.min, r.total.max, r.total.sum}) {
        out += ',';
        if (timed) out += num(v * 1e3);
      }
      for (const auto& p : phases) {
        const PhaseSummary* ps = findPhase(r, p);
        for (int k = 0; k < 4; ++k) {
          out += ",";
          if (!ps) continue;
          const Summary& m = ps->seconds;
          const double v = k == 0 ? m.median : k == 1 ? m.min : k == 2 ? m.max : m.sum;
          out += num(v * 1e3);
        }
      }
      if (r.hasError)
        out += "," + num(r.error.rmse) + "," + num(r.error.psnr) + "," + num(r.error.maxAbs) + "," +
               num(r.error.fractionOver1_255);
      else
        out += ",,,,";
      out += ',';
      if (r.benchViolations >= 0) out += num(r.benchViolations);
      out += ',';
      out += num(r.peakRssMiB);
      for (const auto& c : counters) {
        const double* v = findCounter(r, c);
        out += ',';
        if (v) out += num(*v);
      }
      out += "," + r.imageHash + "," + field(r.sameImageAs) + "," + s.referenceHash;
      if (anyPlayback) out += playbackFields(r.playback);
      out += "\n";
    }
  return out;
}

std::string resultsJson(const BenchReport& report) {
  nlohmann::json j;
  j["command"] = report.command;
  j["frames"] = report.frames;
  j["skipped"] = report.skipped;
  j["scenes"] = nlohmann::json::array();
  for (const auto& s : report.scenes) {
    nlohmann::json js{{"name", s.name},
                      {"mesh", s.mesh},
                      {"array", s.array},
                      {"cells", s.cells},
                      {"size", {s.width, s.height}},
                      {"reference", {{"hash", s.referenceHash},
                                     {"path", s.referencePath},
                                     {"ms", s.referenceSeconds * 1e3},
                                     {"cached", s.referenceCached}}}};
    if (!s.iso.empty()) js["iso"] = s.iso;
    if (!s.volume) js["volume"] = false;
    if (!s.series.empty()) {
      js["series"] = s.series;
      js["series_steps"] = s.seriesSteps;
      js["reference"]["step"] = s.referenceStep;
    }
    js["modes"] = nlohmann::json::array();
    for (const auto& r : s.modes) {
      nlohmann::json jm{{"mode", r.mode},         {"renderer", r.renderer},
                        {"sorter", r.sorter},     {"params", r.params},
                        {"status", r.status},     {"is_reference", r.isReference},
                        {"timed_frames", r.timedFrames},
                        {"warmup_ms", r.warmupSeconds * 1e3},
                        {"peak_rss_mib", r.peakRssMiB},
                        {"image_hash", r.imageHash},
                        {"same_image_as", r.sameImageAs},
                        {"notes", r.notes}};
      if (r.timedFrames > 0) jm["total"] = summaryJson(r.total);
      nlohmann::json wp = nlohmann::json::object();
      for (const auto& [n, v] : r.warmupPhases) wp[n] = v * 1e3;
      jm["warmup_phases_ms"] = wp;
      nlohmann::json ph = nlohmann::json::object();
      for (const auto& p : r.phases) ph[p.name] = summaryJson(p.seconds);
      jm["phases"] = ph;
      if (r.hasError)
        jm["error"] = {{"rmse", r.error.rmse},
                       {"psnr_db", finite(r.error.psnr)},
                       {"max_abs", r.error.maxAbs},
                       {"fraction_over_1_255", r.error.fractionOver1_255}};
      nlohmann::json c = nlohmann::json::object();
      for (const auto& [k, v] : r.counters) c[k] = v;
      jm["counters"] = c;
      jm["bench_visibility_violations"] =
          r.benchViolations >= 0 ? nlohmann::json(r.benchViolations) : nlohmann::json();
      if (r.playback) jm["playback"] = playbackJson(*r.playback);
      js["modes"].push_back(jm);
    }
    j["scenes"].push_back(js);
  }
  return j.dump(2) + "\n";
}

void writeTextFile(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const std::string tmp = path + ".tmp-" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw Error("bench: cannot write " + path);
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw Error("bench: cannot write " + path + ": " + ec.message());
}

}  // namespace ptvr::bench
