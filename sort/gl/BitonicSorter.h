#pragma once
// `bitonic`: Batcher's bitonic sort (1968) in GL compute shaders. Keys are computed on
// the GPU from the mesh's positions and tets (shaders/bitonic_keys.comp: the centroid
// key of sort/DepthKeys.h, in float in the mesh's local frame), the (key, position)
// pairs are sorted on the GPU, and the order stays there (glOrderBuffer()) for the
// renderer to draw from. It is also read back into SortResult::order, so the sorter
// works through the CPU interface; the readback is timed separately (notes,
// lastTimings()) and can be switched off.
//
// Any N: the pair array is padded to the next power of two with sentinel pairs that
// sort after every real one. Ties: pairs compare as (key, position in the input), all
// distinct, so the order is deterministic and is exactly a stable descending sort of
// the GPU's keys. The GPU's keys are float computations of the CPU's double-then-float
// keys and may differ from them in the last bits, so orders agree with `radix`/`std`
// exactly only where keys differ by more than that.
//
// Guarantee: none beyond the keys (centroid depth approximates visibility; see
// DepthKeys.h). SortResult::exact is always false. Only the centroid key is supported.
//
// Pass structure (`variant`, or PTVR_BITONIC_VARIANT=global|fused|local for sorters from
// the registry), all with glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT) between dispatches:
//  - fused (default): up to 4 consecutive steps j, j/2, j/4, j/8 of one k per dispatch,
//    each invocation sorting its 16 pairs in registers; global memory only, no barrier().
//    Fastest on llvmpipe: ~4x fewer dispatches and global passes than `global`, without
//    the shared-memory barriers that are slow there.
//  - global: one dispatch per compare step (k, j), one compare-exchange per invocation;
//    the textbook structure (log2(N)(log2(N)+1)/2 dispatches).
//  - local: the steps with j < 512 (a block of 512 pairs) merged into one shared-memory
//    dispatch per k with barrier() between steps, and all k <= 512 in one pre-sort
//    dispatch; the usual choice for real GPUs, where barriers are cheap.
// Measured on llvmpipe (2 vCPU, shared), keys + sort, 1M cells, medians of 3: fused
// ~0.9 s, local ~2.1 s, global ~2.3 s (ptvr_bitonic_bench; timings vary up to 2x here).
// Limit: at most 65535 * 256 cells (one 1D dispatch per pass).
//
// prepare() and sort() need a current GL 4.3+ context (the one the renderer uses); the
// GL objects belong to it and are deleted by the destructor, which must run while a
// context of the same share group is current (or after all contexts are gone). sort()
// restores the current program and the SSBO bindings it uses (0, 2, 3, 4, 5 of
// shaders/bindings.glsl) to what they were.
#include <cstdint>
#include <string>
#include <vector>

#include "gl/Handles.h"
#include "gl/Program.h"
#include "sort/DepthKeys.h"
#include "sort/Sorter.h"

namespace ptvr {

enum class BitonicVariant { fused, global, local };
// "global" / "fused" / "local"; anything else throws Error listing the valid names.
BitonicVariant parseBitonicVariant(const std::string& name);
std::string toString(BitonicVariant variant);
// PTVR_BITONIC_VARIANT when set (parsed as above), else BitonicVariant::fused.
BitonicVariant defaultBitonicVariant();

struct BitonicOptions {
  BitonicVariant variant = BitonicVariant::fused;
  bool readback = true;  // false: SortResult::order stays empty; use glOrderBuffer()
};

// Wall times of the last sort(), each ended by glFinish (GL timer queries under-report
// on llvmpipe).
struct BitonicTimings {
  double upload = 0;    // subset ids to the GPU
  double sort = 0;      // keys + bitonic passes + order extraction
  double readback = 0;  // order buffer -> SortResult::order
  int dispatches = 0;
};

class BitonicSorter final : public Sorter {
public:
  static constexpr int kFusedMaxSteps = 4;  // fused: up to 16 pairs per invocation

  // Only DepthKeyKind::centroid; power throws Error naming the supported key.
  explicit BitonicSorter(DepthKeyKind key = DepthKeyKind::centroid, BitonicOptions options = {});
  std::string name() const override { return "bitonic"; }
  void prepare(const TetMesh& mesh) override;
  SortResult sort(const SortView& view, std::span<const std::uint32_t> cells = {}) override;
  // The order is always in glOrderBuffer(); onGpu() says it is ONLY there (readback off),
  // so renderers that cannot draw from the buffer yet still work with the default.
  bool onGpu() const override { return !options_.readback; }
  bool needsGL() const override { return true; }
  unsigned glOrderBuffer() const override { return order_.id(); }

  const BitonicOptions& options() const { return options_; }
  const BitonicTimings& lastTimings() const { return timings_; }

private:
  void buildPrograms();
  void ensureCapacity(std::size_t padded, std::size_t count);
  int runBitonic(std::uint32_t padded);

  BitonicOptions options_;
  const TetMesh* mesh_ = nullptr;
  Program keys_, global_, localPresort_, localMerge_, orderProgram_;
  Program fused_[kFusedMaxSteps + 1];  // [m]: m steps per dispatch (m >= 2)
  GLBuffer positions_, tets_, subset_, pairs_, order_;
  std::size_t pairCapacity_ = 0, orderCapacity_ = 0, subsetCapacity_ = 0;
  BitonicTimings timings_;
};

}  // namespace ptvr
