#pragma once
// What one frame shows: a mesh, the scalar array to map, a camera, a transfer function,
// and the image size. Passed explicitly to every renderer; there is no global state.
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "core/Camera.h"
#include "core/Image.h"
#include "core/IsoSurface.h"
#include "core/TetMesh.h"
#include "core/TransferFunction.h"

namespace ptvr {

namespace bricks {
class BrickPartition;
}

struct Scene {
  const TetMesh* mesh = nullptr;
  // The mesh as bricks already made (a brick cache on disk, bricks/BrickCache.h): the
  // bricked renderer (render/BrickedRenderer.h) draws these, and `mesh` may be null.
  std::shared_ptr<const bricks::BrickPartition> bricks;
  std::size_t array = 0;  // index into mesh->arrays
  Camera camera;
  TransferFunction tf;
  int width = 512, height = 512;
  // Iso-surfaces of the same array, any number, in any order (core/IsoSurface.h says how
  // they are hit, shaded and composited). Renderers compute gradients
  // (TetMesh::vertexGradients) only when there is at least one.
  std::vector<IsoSurface> isoSurfaces;
  bool volume = true;  // false: the iso-surfaces alone, no volume emission or absorption
  Light light;
  // A frame of an interaction (the viewer's reduced-scale frames while a camera or a
  // transfer-function point is dragged): a stage whose transfer-function data takes
  // longer than a frame to rebuild may draw with the last data while it rebuilds in the
  // background (stages/BackgroundBuild.h; counter "tf tables pending"). Off: exact.
  bool interactive = false;
  // What is already drawn in front of this mesh (render/BrickedRenderer.h: the bricks
  // before this one, front to back), premultiplied, width × height; null: nothing. The
  // caller composites the frame's image behind it. A renderer that stops rays early
  // (raycast's --max-opacity) counts its opacity, so that a ray stops where it would
  // have stopped in the whole mesh; the others ignore it.
  const ImageRGBA* front = nullptr;
  // Only these pixels can show the mesh (render/BrickedRenderer.h: the brick's box on
  // screen); a renderer may leave the others empty (raycast traces only these). None:
  // the whole image.
  std::optional<PixelRect> region;
};

}  // namespace ptvr
