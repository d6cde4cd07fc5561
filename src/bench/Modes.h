#pragma once
// The modes `ptvr bench` measures: every registered renderer (but "reference", which is
// what the others are measured against) × every sorter it can use × every value of each
// renderer-specific parameter (RendererOptions::params). New sorters join from the sorter
// registry and new renderers from the renderer registry without changes here; a
// renderer's own parameters come from the table in Modes.cpp until the renderer registry
// can list them itself.
#include <string>
#include <vector>

#include "render/Renderer.h"

namespace ptvr::bench {

struct BenchMode {
  std::string name;  // "hapt/radix/interp=exact/integrate=ppi"; "reference"
  std::string renderer;
  RendererOptions options;
};

// One renderer-specific parameter and its values (the first is the renderer's default).
struct ModeParam {
  std::string key;
  std::vector<std::string> values;
};

// What a renderer offers to the bench.
struct RendererModes {
  bool usesSorter = false;
  std::vector<ModeParam> params;
};
RendererModes rendererModes(const std::string& renderer);

// Every mode of `renderer` (the cross product of its sorters and parameter values), with
// `base` supplying backend and threads. For "reference": the one mode "reference".
std::vector<BenchMode> benchModes(const std::string& renderer, const RendererOptions& base = {});
// benchModes() of every registered renderer except "reference", in registry order.
std::vector<BenchMode> allBenchModes(const RendererOptions& base = {});

// `pattern`: comma-separated shell globs (core/Glob.h, fnmatch's dialect), each matched against the whole
// name; "" or "*" matches all.
bool matchesPattern(const std::string& name, const std::string& pattern);

// allBenchModes() filtered by `pattern`; an item that is exactly "reference" adds the
// reference itself as a mode (a sanity check: its error must be 0). Throws Error listing
// the modes when a non-empty pattern matches nothing.
std::vector<BenchMode> selectModes(const std::string& pattern, const RendererOptions& base = {});

}  // namespace ptvr::bench
