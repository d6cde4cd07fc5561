#pragma once
// Writes a BenchReport as CSV (one row per scene × mode, every figure in its own column;
// phase and counter columns are the union over all rows, empty where a row has none)
// and as JSON (the same, nested; tools/plot_bench.py reads it). Times in milliseconds.
// Playback rows (issue #8) add play_* / static_* columns at the end of every row, only
// when the report has one, and a "playback" object in JSON; other output is unchanged.
#include <string>

#include "bench/BenchRunner.h"

namespace ptvr::bench {

std::string resultsCsv(const BenchReport& report);
std::string resultsJson(const BenchReport& report);
// Writes `text` to `path` atomically (temporary file, then rename); Error names the path.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace ptvr::bench
