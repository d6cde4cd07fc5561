#include <iostream>
#include <memory>

#include "cli/Commands.h"
#include "cli/Options.h"
#include "io/MeshInfo.h"

namespace ptvr::cli {

Run addInfoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Print counts, bounds, ranges, boundary and quality of a mesh");
  auto mesh = std::make_shared<scene::MeshOptions>();
  addMeshOptions(*cmd, *mesh);
  return [cmd, mesh]() -> int {
    if (!*cmd) return -1;
    const TetMesh m = scene::loadMesh(*mesh, scene::ArraysNeeded::All);
    std::cout << describeMesh(m);
    return 0;
  };
}

}  // namespace ptvr::cli
