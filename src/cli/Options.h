#pragma once
// The command line's side of the shared options (scene/ViewOptions.h): the CLI11 options
// every render-like command adds, and the help texts they share.
#include <CLI/CLI.hpp>

#include "bricks/BrickBudget.h"
#include "scene/OptionParse.h"
#include "scene/ViewOptions.h"

namespace ptvr::cli {

// Adds the mesh positional argument and its options (--q, --format, --array, --time-step,
// --sanitize).
void addMeshOptions(CLI::App& app, scene::MeshOptions& mesh);
// Adds --brick-cells and --gpu-memory, the size of the bricks a mesh is cut into
// (bricks/BrickBudget.h).
void addBrickOptions(CLI::App& app, bricks::BudgetOptions& budget);
// Adds every shared render option (camera, TF, size, renderer, backend, ...).
void addViewOptions(CLI::App& app, scene::ViewOptions& view);

// The forms of series `play` and `view` accept, for their --help.
inline constexpr const char* kSeriesForms =
    "a .pvd collection; a printf pattern (run_%04d.vtu); a file whose name ends in digits "
    "(run_0000.vtu: its numbered siblings); or one file whose arrays are the steps (--array GLOB)";
}  // namespace ptvr::cli
