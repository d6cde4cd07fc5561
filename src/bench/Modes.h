#pragma once
// The modes `ptvr bench` measures: every registered renderer (but "reference", which is
// what the others are measured against) × every sorter it can use × every value of each
// renderer-specific parameter (RendererOptions::params). New sorters join from the sorter
// registry, new renderers and their parameters from the renderer registry (what each
// renderer declared, render/RendererParams.h), without changes here.
#include <string>
#include <vector>

#include "render/Renderer.h"

namespace ptvr::bench {

struct BenchMode {
  std::string name;  // "hapt/radix/interp=exact/integrate=ppi"; "reference"
  std::string renderer;
  RendererOptions options;
};

// What a renderer offers to the bench: its sorter axis and its declared parameters.
struct RendererModes {
  bool usesSorter = false;
  RendererParams params;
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

// The mode a plain `ptvr render` draws with (`--renderer auto`, every parameter at its
// declared default), named "default=<its mode name>", e.g. "default=raycast/device=cpu/
// max-opacity=0.999". The choice depends on the GL device, not on the scene: the same for
// every scene of a run.
BenchMode defaultMode(const RendererOptions& base = {});
inline constexpr const char* kDefaultModePrefix = "default=";
// Whether `name` is defaultMode()'s: every scene measures it, whatever its own `modes`.
inline bool isDefaultMode(const std::string& name) { return name.rfind(kDefaultModePrefix, 0) == 0; }

// allBenchModes() filtered by `pattern`; an item that is exactly "reference" adds the
// reference itself as a mode (a sanity check: its error must be 0), and "default" adds
// defaultMode(). Throws Error listing
// the modes when a non-empty pattern matches nothing.
std::vector<BenchMode> selectModes(const std::string& pattern, const RendererOptions& base = {});

}  // namespace ptvr::bench
