#pragma once
// The `ptvr` subcommands. Each registers its options on a CLI11 subcommand and returns
// the function that runs it once the command line has been parsed.
#include <functional>

#include <CLI/CLI.hpp>

namespace ptvr::cli {

using Run = std::function<int()>;

Run addInfoCommand(CLI::App& app);
Run addRenderCommand(CLI::App& app);
Run addConvertCommand(CLI::App& app);
Run addCompareCommand(CLI::App& app);
Run addBenchCommand(CLI::App& app);
// `ptvr play`: a time series to numbered frames (play/Player.h).
Run addPlayCommand(CLI::App& app);
// Only when built with the viewer (PTVR_WITH_VIEWER: GLFW and Dear ImGui).
Run addViewCommand(CLI::App& app);

}  // namespace ptvr::cli
