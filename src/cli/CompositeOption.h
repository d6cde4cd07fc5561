#pragma once
// `--composite` for the commands that run under mpirun (render, play, bench): IceT's
// single-image strategy, by the names mpi/IceTComposite.h declares. Only with MPI.
#include <string>

#include <CLI/CLI.hpp>

#include "mpi/IceTComposite.h"

namespace ptvr::cli {

// `what`: how the command uses the ranks, said in parentheses after the strategies ("" none).
inline void addCompositeOption(CLI::App* cmd, std::string& strategy, const std::string& what) {
  std::string names;
  for (const std::string& n : mpi::compositeStrategies()) names += (names.empty() ? "" : "|") + n;
  cmd->add_option("--composite", strategy,
                  "Under mpirun: IceT's single-image compositing strategy, " + names +
                      (what.empty() ? std::string() : " (" + what + ")"))
      ->capture_default_str()
      ->group("MPI");
}

}  // namespace ptvr::cli
