#pragma once
// The visibility-sorter interface: given a view, a back-to-front order of the cells of a
// tetrahedral mesh. Sorters are created by name (createSorter) from the one list in
// SorterRegistry.h: the CPU sorters of ptvr_sort, and the GL ones of ptvr_sort_gl once
// registerGlSorters() has run; one test suite (tests/sort/SorterTest.cpp) runs against
// all of them.
//
// What "back to front" means here is fixed by countVisibilityViolations (below): for every
// interior face, the cell on the far side of the face plane (seen from the eye) must come
// before the cell on the near side. An order with no violated face is exact for meshes
// whose boundary is convex (Williams, "Visibility Ordering Meshed Polyhedra", TOG 1992).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace ptvr {

class TetMesh;
struct Camera;

// What a sorter needs from the camera, in world coordinates.
struct SortView {
  glm::dvec3 eye{0.0};        // camera position
  glm::dvec3 direction{0, 0, -1};  // unit direction of projection (eye -> focal point)
  bool parallel = false;      // orthographic: only `direction` matters
  bool operator==(const SortView&) const = default;
};

// eye = position, direction = normalize(focalPoint - position), parallel = parallel.
SortView sortViewFrom(const Camera& camera);

struct SortResult {
  std::vector<std::uint32_t> order;  // back-to-front cell ids (CPU sorters)
  bool exact = false;           // the order is guaranteed correct for this mesh and view
  std::size_t cyclesBroken = 0;  // MPVONC: cells released to break visibility cycles
  double seconds = 0;           // the sorter's own wall time for this call
  std::vector<std::string> notes;
};

class Sorter {
public:
  virtual ~Sorter() = default;
  virtual std::string name() const = 0;
  // View-independent precomputation (face planes, centroids, adjacency); called once per
  // mesh. The sorter keeps a pointer to `mesh`: it must outlive the sorter's use of it.
  virtual void prepare(const TetMesh& mesh) = 0;
  // Back-to-front order of `cells` (empty span = all cells). Cell ids must be valid and
  // distinct; a bad id throws Error naming it.
  virtual SortResult sort(const SortView& view, std::span<const std::uint32_t> cells = {}) = 0;
  // True when the order lives on the GPU (bitonic); the renderer then draws from the
  // sorter's buffer instead of SortResult::order.
  virtual bool onGpu() const { return false; }
  // True when prepare() and sort() need a current GL 4.3+ context (bitonic); suites and
  // front ends without one skip such sorters.
  virtual bool needsGL() const { return false; }
  // The GL buffer holding the last sort()'s back-to-front cell ids as uint32 (valid until
  // the next sort() or prepare()), or 0 when the sorter has none. Never 0 when onGpu();
  // a GL sorter that also reads its order back (bitonic by default) has both.
  virtual unsigned glOrderBuffer() const { return 0; }
  // True when the order of two cells can depend on the cells between them. MPVONC orders
  // cells through the faces they share, so sorting a subset that leaves out the cells
  // between two kept ones (a culled transparent region) drops the arcs that ordered them,
  // and the release heuristic decides instead; on a non-convex mesh even a subset that
  // keeps every cell along the drawn rays (frustum culling) changes which cells start the
  // sort. A renderer that culls cells must then sort all of them and drop the culled ones
  // from the order afterwards; the cells it draws keep the order they have without
  // culling. Key sorters (radix, std,
  // bitonic) order each cell by its own key: the order of a subset is the full order
  // restricted to it, and they return false.
  virtual bool ordersThroughNeighbors() const { return false; }
};

// Options every sorter accepts (those that do not use one ignore it).
struct SorterOptions {
  // Depth key of the key sorters and of MPVONC's heuristics: "centroid" (default) or
  // "power" (exact for Delaunay meshes, see sort/DepthKeys.h); parseDepthKeyKind reads it.
  std::string key = "centroid";
};

// A sorter by name; an unknown name throws Error listing the registered ones:
//   "--sorter: unknown sorter 'x'; valid: bitonic, mpvonc, radix, std"
// An unknown options.key throws "--sort-key: unknown depth key 'x'; valid: centroid, power".
std::unique_ptr<Sorter> createSorter(const std::string& name, const SorterOptions& options = {});
// The registered names, in registry order.
std::vector<std::string> sorterNames();

// Visibility check, independent of any sorter: for each interior face whose two cells
// both appear in `order`, the cell behind the face plane (the one on the far side from
// the eye) must come before the cell in front of it. Returns the number of faces whose
// cells are in the wrong order. Faces whose plane contains the eye (or, for parallel
// views, the direction) and degenerate faces impose no order and are never counted.
std::size_t countVisibilityViolations(const TetMesh& mesh, const SortView& view,
                                      std::span<const std::uint32_t> order);

// The violations of the order the sorter called `name` gives in this view, from one extra
// sort (for --stats and bench, outside any frame's timing). nullopt for sorters that need
// a GL context (bitonic sorts the same centroid keys as radix and std, so its count is
// theirs up to float rounding of the keys).
struct SorterViolations {
  std::size_t faces = 0;
  bool exact = false;  // the sorter guarantees the order for this mesh and view
};
std::optional<SorterViolations> countSorterViolations(const std::string& name, const TetMesh& mesh,
                                                      const SortView& view);

}  // namespace ptvr
