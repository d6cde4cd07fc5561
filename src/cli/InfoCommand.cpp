#include <iostream>
#include <memory>

#include <unistd.h>

#include "bricks/BrickPartition.h"
#include "bricks/BrickReport.h"
#include "cli/Commands.h"
#include "cli/Options.h"
#include "io/MeshInfo.h"

namespace ptvr::cli {

Run addInfoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "info", "Print counts, bounds, ranges, boundary and quality of a mesh (and its bricks, with "
              "--brick-cells or --gpu-memory)");
  auto mesh = std::make_shared<scene::MeshOptions>();
  auto budget = std::make_shared<bricks::BudgetOptions>();
  addMeshOptions(*cmd, *mesh);
  addBrickOptions(*cmd, *budget);
  return [cmd, mesh, budget]() -> int {
    if (!*cmd) return -1;
    const bricks::Budget b = bricks::makeBudget(*budget);  // option errors before the read
    auto m = std::make_shared<const TetMesh>(scene::loadMesh(*mesh, scene::ArraysNeeded::All));
    std::cout << describeMesh(*m);
    if (budget->given()) {
      const bricks::BrickPartition p = bricks::partitionMesh(m, b, {isatty(STDERR_FILENO) != 0, 0});
      std::cout << bricks::describePartition(p, b);
    }
    return 0;
  };
}

}  // namespace ptvr::cli
