#include <iostream>
#include <memory>
#include <unistd.h>

#include "cli/Commands.h"
#include "cli/Options.h"
#include "core/Error.h"
#include "io/NumberFormat.h"
#include "io/MeshWriter.h"
#include "scene/BrickCacheBuild.h"

namespace ptvr::cli {

Run addConvertCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "convert", "Read any supported mesh, split its cells into tetrahedra, write a .vtu, or its bricks as a "
                 "brick cache (--bricks DIR)");
  auto mesh = std::make_shared<scene::MeshOptions>();
  auto out = std::make_shared<std::string>();
  auto cacheDir = std::make_shared<std::string>();
  auto budget = std::make_shared<bricks::BudgetOptions>();
  addMeshOptions(*cmd, *mesh);
  cmd->add_option("output", *out, "Output .vtu file (written atomically)");
  cmd->add_option("--bricks", *cacheDir,
                  "Write the mesh's bricks as the brick cache DIR (docs/brick-cache.md; written atomically, "
                  "replacing what DIR held), for `ptvr render --brick-cache DIR`; needs --brick-cells or --gpu-memory")
      ->group("Bricks");
  addBrickOptions(*cmd, *budget);
  return [cmd, mesh, out, cacheDir, budget]() -> int {
    if (!*cmd) return -1;
    if (out->empty() && cacheDir->empty()) throw Error("convert: give an output .vtu, or --bricks DIR, or both");
    if (!out->empty() && (out->size() < 4 || out->substr(out->size() - 4) != ".vtu"))
      throw Error("convert: output '" + *out + "' must end in .vtu");
    if (cacheDir->empty() && budget->given())
      throw Error(std::string(budget->brickCells ? "--brick-cells" : "--gpu-memory") +
                  ": convert cuts bricks only for --bricks DIR");
    if (!out->empty()) {
      const TetMesh m = scene::loadMesh(*mesh, scene::ArraysNeeded::All);
      writeVtu(m, *out);
      std::cerr << "ptvr convert: wrote " << m.cellCount() << " tetrahedra, " << m.vertexCount() << " vertices, "
                << m.arrays.size() << " point arrays to " << *out << "\n";
    }
    if (!cacheDir->empty()) {
      const scene::BrickCacheBuild b =
          scene::buildBrickCache(*mesh, scene::ArraysNeeded::All, *budget, *cacheDir,
                                 isatty(STDERR_FILENO) != 0, "convert --bricks");
      std::cerr << "ptvr convert: wrote the brick cache " << *cacheDir << ": " << b.bricks << " bricks of "
                << b.cells << " tetrahedra (+" << b.cellsAdded << " by clipping), " << b.arrays << " point arrays, "
                << io::mib(double(b.bytes)) << "; read " << b.readSeconds << " s, cut " << b.cutSeconds
                << " s, write " << b.writeSeconds << " s\n";
    }
    return 0;
  };
}

}  // namespace ptvr::cli
