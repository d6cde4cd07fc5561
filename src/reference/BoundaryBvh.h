#pragma once
// A bounding-volume hierarchy over the boundary triangles of a tetrahedral mesh, to find
// every place where a ray enters the mesh (non-convex meshes are entered several times).
// Triangles are oriented so that a ray enters through them when all three edge tests of
// RayEdgeTest.h are negative; the test is the one the walk uses, so entries and exits
// agree on shared edges.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "reference/BoundaryTriangles.h"

namespace ptvr::reference {

struct BoundaryHit {
  double t;       // distance along the ray
  double scalar;  // interpolated at the hit point
  std::uint32_t cell;
  std::uint8_t face;
};

class BoundaryBvh {
public:
  BoundaryBvh() = default;
  // positions: local (double) vertex positions; scalars: per vertex.
  BoundaryBvh(std::vector<BoundaryTriangle> triangles, const std::vector<glm::dvec3>& positions);

  // Appends every boundary triangle the line o + t·d enters through with t ≤ tMax, in no
  // particular order. positions/scalars must be the ones the BVH was built from.
  void enteringHits(const glm::dvec3& o, const glm::dvec3& d, double tMax,
                    const std::vector<glm::dvec3>& positions, const std::vector<double>& scalars,
                    std::vector<BoundaryHit>& out) const;

  std::size_t triangleCount() const { return tris_.size(); }
  std::size_t nodeCount() const { return nodes_.size(); }

private:
  struct Node {
    glm::dvec3 lo, hi;
    std::uint32_t first, count;  // leaf: triangle range; inner: count 0, first = right child
  };
  std::uint32_t build(std::uint32_t begin, std::uint32_t end, std::vector<glm::dvec3>& centroids,
                      const std::vector<glm::dvec3>& positions);

  std::vector<BoundaryTriangle> tris_;
  std::vector<Node> nodes_;
};

}  // namespace ptvr::reference
