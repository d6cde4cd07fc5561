#pragma once
// The console table `ptvr bench` prints while it runs: a line per scene, a header, and a
// row per mode (static modes: time against error; playback modes: time per phase and
// rate). The CSV and JSON files (bench/Results.h) carry the same results in full.
#include <ostream>
#include <string>

#include "bench/BenchRunner.h"

namespace ptvr::bench {

void printSceneLine(std::ostream& table, const SceneResult& sr, const std::string& what);
void printHeader(std::ostream& os);
void printRow(std::ostream& os, const ModeResult& r);
void printPlaybackHeader(std::ostream& os);
void printPlaybackRow(std::ostream& os, const ModeResult& r);

}  // namespace ptvr::bench
