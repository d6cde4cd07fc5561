#pragma once
// The shared options (ViewOptions.h) as one table: each option's key, help, group and the
// parser that reads its text into the options. Every front end is made from this table:
// the command line adds `--KEY` per row (cli/Options.cpp), Python accepts `KEY=` with
// dashes as underscores (src/python), so the two cannot drift apart. Renderer parameters
// are not rows: they come from the renderers' declarations (render/RendererParams.h), and
// setOption() accepts them by the same rule as the command line.
//
// A row's parser throws Error naming `--KEY` and the text at fault; numbers are read by
// finiteNumber (OptionParse.h), so a Python float written with repr() reads back exactly.
#include <functional>
#include <string>
#include <vector>

#include "bricks/BrickBudget.h"
#include "scene/ViewOptions.h"

namespace ptvr::scene {

template <class Target>
struct OptionRow {
  std::string key;       // "unit-distance": --unit-distance, Python unit_distance=
  std::string group;     // the --help section
  std::string help;      // one paragraph for --help and the Python docstring
  bool flag = false;     // takes no value (--parallel); Python: True sets it
  std::string typeName;  // for --help, e.g. "X,Y,Z"
  std::string defaultText;  // shown in --help; empty: none worth showing
  std::function<void(Target&, const std::string&)> set;
};
using MeshOptionRow = OptionRow<MeshOptions>;
using BrickOptionRow = OptionRow<bricks::BudgetOptions>;
using ViewOptionRow = OptionRow<ViewOptions>;

// How the mesh file is read (--q, --format, --array, --time-step, --sanitize), without
// the positional mesh path.
std::vector<MeshOptionRow> meshOptionRows();
// How bricks are sized (--brick-cells, --gpu-memory): part of viewOptionRows (they fill
// RendererOptions::bricks), and `ptvr info`'s own.
std::vector<BrickOptionRow> brickOptionRows();
// Every other shared option: camera, transfer function, iso-surfaces, output, renderer,
// bricks.
// Built on each call (help texts list the registered renderers, sorters and presets).
std::vector<ViewOptionRow> viewOptionRows();

// Sets the shared option or renderer parameter `key` ("azimuth", "unit-distance"; a key
// some registered renderer declares, e.g. "interp") from its text, as the command line
// would; a flag takes "" or "on". Throws Error naming the option for a bad value, and
// for an unknown key an Error listing the valid ones.
void setOption(ViewOptions& view, const std::string& key, const std::string& text);
// The keys setOption accepts: the mesh rows, the view rows, then every renderer parameter.
std::vector<std::string> optionKeys();

}  // namespace ptvr::scene
