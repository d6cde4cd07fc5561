#pragma once
// Where rays enter the mesh: Embree (Debian's libembree-dev) over the oriented boundary
// triangles. One query per ray collects every triangle the line enters through (an
// intersection filter records each entering hit and rejects it, so Embree goes on), and
// the walk starts at each in ray order that lies beyond the point the previous walk
// reached, as the reference does with its own BVH. Asking instead for the nearest entry
// beyond each exit lost the re-entries at touching boundary faces (Oxygen Post's grid
// seam: Embree's float t of the coincident face lands just before the exit), measured as
// a max error of 0.98 against the reference. GL-free.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "raycast/WalkMesh.h"

struct RTCDeviceTy;
struct RTCSceneTy;

namespace ptvr::raycast {

struct Entry {
  std::int32_t triangle = -1;  // index into WalkMesh::boundary; -1: no entry
  float t = 0.f;
};

class BoundaryEntries {
public:
  BoundaryEntries() = default;
  // Keeps a pointer to mesh.boundaryNormals (the filter reads them).
  explicit BoundaryEntries(const WalkMesh& mesh);
  ~BoundaryEntries();
  BoundaryEntries(BoundaryEntries&& o) noexcept;
  BoundaryEntries& operator=(BoundaryEntries&& o) noexcept;
  BoundaryEntries(const BoundaryEntries&) = delete;
  BoundaryEntries& operator=(const BoundaryEntries&) = delete;

  // Every boundary triangle that the line o + t·d (normalised space, unit d) enters
  // through with t ≤ tMax, sorted by t, into `out` (cleared first). Thread-safe.
  void entering(const glm::vec3& o, const glm::vec3& d, float tMax, std::vector<Entry>& out) const;

private:
  void release();
  RTCDeviceTy* device_ = nullptr;
  RTCSceneTy* scene_ = nullptr;
};

}  // namespace ptvr::raycast
