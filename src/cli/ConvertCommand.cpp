#include <iostream>
#include <memory>

#include "cli/Commands.h"
#include "cli/Options.h"
#include "core/Error.h"
#include "io/MeshWriter.h"

namespace ptvr::cli {

Run addConvertCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "convert", "Read any supported mesh, split its cells into tetrahedra, write a .vtu");
  auto mesh = std::make_shared<scene::MeshOptions>();
  auto out = std::make_shared<std::string>();
  addMeshOptions(*cmd, *mesh);
  cmd->add_option("output", *out, "Output .vtu file (written atomically)")->required();
  return [cmd, mesh, out]() -> int {
    if (!*cmd) return -1;
    if (out->size() < 4 || out->substr(out->size() - 4) != ".vtu")
      throw Error("convert: output '" + *out + "' must end in .vtu");
    const TetMesh m = scene::loadMesh(*mesh, scene::ArraysNeeded::All);
    writeVtu(m, *out);
    std::cerr << "ptvr convert: wrote " << m.cellCount() << " tetrahedra, " << m.vertexCount()
              << " vertices, " << m.arrays.size() << " point arrays to " << *out << "\n";
    return 0;
  };
}

}  // namespace ptvr::cli
