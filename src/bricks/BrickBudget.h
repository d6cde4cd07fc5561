#pragma once
// How big a brick may be: at most N cells (`--brick-cells N`), or sized by what may stay
// resident on the GPU (`--gpu-memory SIZE`, e.g. 256M), counted with the per-cell and
// per-vertex costs of the GL renderers' buffers (GpuFootprint). Without either, there is
// no limit: the mesh is one brick.
//
// --gpu-memory SIZE is the whole resident set, not one brick: a mesh that fits SIZE stays
// one brick; a larger one is cut into bricks of at most SIZE/2, so that the other half can
// hold the brick being streamed through while the resident ones stay (bricks/
// BrickResidency.h says which stay).
#include <cstddef>
#include <optional>
#include <string>


namespace ptvr::bricks {

// What the budget options say, as given (filled by a front end, checked by brickBudget).
struct BudgetOptions {
  std::optional<std::size_t> brickCells;  // --brick-cells N
  std::optional<std::string> gpuMemory;   // --gpu-memory SIZE
  bool given() const { return brickCells || gpuMemory; }
  bool operator==(const BudgetOptions&) const = default;
};

// The bytes a brick keeps on the GPU while it is drawn, per cell and per vertex: the
// cells as uvec4 (16) and the visibility order (4) per cell (stages/MeshUpload,
// stages/OrderStage); positions as vec4 (16) and the scalars twice (8, the two upload
// slots) per vertex. Lit iso-surfaces add a vec4 gradient per vertex, not counted here.
struct GpuFootprint {
  static constexpr double kPerCell = 16 + 4;
  static constexpr double kPerVertex = 16 + 2 * 4;
  static double bytes(std::size_t cells, std::size_t vertices) {
    return kPerCell * double(cells) + kPerVertex * double(vertices);
  }
};

// A brick fits when perCell·cells + perVertex·vertices ≤ limit.
struct Budget {
  double perCell = 1, perVertex = 0;
  double limit = 0;           // per brick; 0: no limit
  double resident = 0;        // --gpu-memory: bytes all resident bricks may hold; 0: no limit
  std::string description;    // "1000000 cells (--brick-cells)", for reports
  bool unlimited() const { return limit <= 0; }
  // The budget a mesh of this size is cut with: under --gpu-memory, no limit when the
  // whole mesh fits the resident bytes (one brick), else this one.
  Budget forMesh(std::size_t cells, std::size_t vertices) const {
    Budget b = *this;
    if (resident > 0 && cost(cells, vertices) <= resident) b.limit = 0;
    return b;
  }
  double cost(std::size_t cells, std::size_t vertices) const {
    return perCell * double(cells) + perVertex * double(vertices);
  }
  bool fits(std::size_t cells, std::size_t vertices) const {
    return unlimited() || cost(cells, vertices) <= limit;
  }
};

// "256M", "1.5G", "4096", "64KiB": bytes (K, M, G, T are powers of 1024; an optional
// trailing "B" or "iB"). Throws Error naming `option` for anything else or for zero.
std::size_t parseByteSize(const std::string& option, const std::string& text);

// The budget the options ask for; throws Error naming the option when both are given,
// when --brick-cells is 0, or when --gpu-memory holds less than one cell.
Budget makeBudget(const BudgetOptions& options);

}  // namespace ptvr::bricks
