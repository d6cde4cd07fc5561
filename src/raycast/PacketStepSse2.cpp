#include "raycast/PacketStep.h"

namespace ptvr::raycast {

void stepLanesSse2(Lanes& lanes, const WalkMesh::Cell* cells, const glm::vec4* vertices) {
  stepLanesXsimd<xsimd::sse2>(lanes, cells, vertices);
}

}  // namespace ptvr::raycast
