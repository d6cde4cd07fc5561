#pragma once
// Whom a stage works for, so that what it says names the renderer: errors start with
// `renderer` ("HaptRenderer: wing.vtu: the positions buffer (...) needs ..."), GL objects
// are labelled "<label> positions", "<label> order", ... for apitrace and RenderDoc.
#include <string>

#include "core/TetMesh.h"

namespace ptvr {

struct StageOwner {
  std::string renderer;  // "HaptRenderer"
  std::string label;     // "hapt"

  // How messages name the mesh: "HaptRenderer: wing.vtu" ("<memory>" without a path).
  std::string where(const TetMesh& mesh) const {
    return renderer + ": " + (mesh.sourcePath.empty() ? std::string("<memory>") : mesh.sourcePath);
  }
};

}  // namespace ptvr
