// Compiled with -mavx2 (CMakeLists.txt) and called only where the CPU has AVX2.
#include "raycast/PacketStep.h"

namespace ptvr::raycast {

void stepLanesAvx2(Lanes& lanes, const WalkMesh::Cell* cells, const glm::vec4* vertices) {
  stepLanesXsimd<xsimd::avx2>(lanes, cells, vertices);
}

}  // namespace ptvr::raycast
