#include "sort/gl/BitonicSorter.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <utility>

#include <glm/vec4.hpp>

#include "core/Error.h"
#include "core/TetMesh.h"
#include "gl/Bindings.h"
#include "gl/GpuPass.h"

namespace ptvr {

namespace {

constexpr std::uint32_t kLocalSize = 256;                // local_size_x of every pass
constexpr std::uint32_t kLocalBlock = 2 * kLocalSize;    // pairs per shared-memory block
constexpr std::uint32_t kMaxGroups = 65535;              // GL's guaranteed minimum
// Largest padded size one 1D dispatch covers (the keys pass runs one invocation per slot).
constexpr std::uint64_t kMaxPadded = std::uint64_t(kMaxGroups) * kLocalSize;

std::uint32_t groupsFor(std::uint64_t invocations) {
  return static_cast<std::uint32_t>((invocations + kLocalSize - 1) / kLocalSize);
}

std::uint64_t nextPowerOfTwo(std::uint64_t n) {
  std::uint64_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

// Between dependent dispatches: the next one reads what this one wrote to SSBOs.
void storageBarrier() { glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT); }

void bindStorage(GLuint index, const GLBuffer& buffer) {
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, index, buffer.id());
}

// sort() runs inside the renderer's frame, which may have its own buffers on the same
// binding points (positions, tets, order): put back the program and the SSBO bindings
// it found (as whole-buffer bindings; a glBindBufferRange range is not restored).
class SavedComputeState {
public:
  explicit SavedComputeState(std::initializer_list<GLuint> indices) {
    glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
    for (GLuint i : indices) {
      GLint b = 0;
      glGetIntegeri_v(GL_SHADER_STORAGE_BUFFER_BINDING, i, &b);
      saved_.push_back({i, static_cast<GLuint>(b)});
    }
  }
  ~SavedComputeState() {
    glUseProgram(static_cast<GLuint>(program_));
    for (const auto& [index, buffer] : saved_) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, index, buffer);
  }
  SavedComputeState(const SavedComputeState&) = delete;
  SavedComputeState& operator=(const SavedComputeState&) = delete;

private:
  GLint program_ = 0;
  std::vector<std::pair<GLuint, GLuint>> saved_;
};

}  // namespace

BitonicVariant parseBitonicVariant(const std::string& name) {
  if (name == "global") return BitonicVariant::global;
  if (name == "fused") return BitonicVariant::fused;
  if (name == "local") return BitonicVariant::local;
  throw Error("PTVR_BITONIC_VARIANT: unknown bitonic variant '" + name +
              "'; valid: global, fused, local");
}

std::string toString(BitonicVariant variant) {
  switch (variant) {
    case BitonicVariant::global: return "global";
    case BitonicVariant::fused: return "fused";
    case BitonicVariant::local: return "local";
  }
  return "?";
}

BitonicVariant defaultBitonicVariant() {
  const char* env = std::getenv("PTVR_BITONIC_VARIANT");
  return env && *env ? parseBitonicVariant(env) : BitonicVariant::fused;
}

BitonicSorter::BitonicSorter(DepthKeyKind key, BitonicOptions options) : options_(options) {
  if (key != DepthKeyKind::centroid)
    throw Error("BitonicSorter: depth key '" + toString(key) +
                "' is not supported on the GPU; supported: centroid");
}

void BitonicSorter::buildPrograms() {
  if (keys_.id() != 0) return;
  // Only what this variant dispatches: each compile costs ~0.1 s on llvmpipe.
  keys_ = Program::build({.compute = "bitonic_keys.comp"});
  global_ = Program::build({.compute = "bitonic_global.comp"});
  orderProgram_ = Program::build({.compute = "bitonic_order.comp"});
  if (options_.variant == BitonicVariant::local) {
    localPresort_ =
        Program::build({.compute = "bitonic_local.comp", .defines = {"PTVR_BITONIC_PRESORT"}});
    localMerge_ = Program::build({.compute = "bitonic_local.comp"});
  }
  if (options_.variant == BitonicVariant::fused)
    for (int m = 2; m <= kFusedMaxSteps; ++m)
      fused_[m] = Program::build({.compute = "bitonic_fused.comp",
                                  .defines = {"PTVR_BITONIC_STEPS " + std::to_string(m)}});
}

void BitonicSorter::prepare(const TetMesh& mesh) {
  // The loader resolves entry points only once some context was made current.
  if (!glDispatchCompute)
    throw Error("BitonicSorter::prepare: no GL context is current (bitonic needs GL 4.3+)");
  mesh_ = &mesh;
  buildPrograms();
  const std::size_t nv = mesh.vertexCount(), nc = mesh.cellCount();
  if (nc > kMaxPadded)
    throw Error("BitonicSorter::prepare: " + mesh.sourcePath + " has " + std::to_string(nc) +
                " cells; at most " + std::to_string(kMaxPadded) + " are supported");
  std::vector<glm::vec4> p(nv);
  for (std::size_t v = 0; v < nv; ++v) p[v] = glm::vec4(mesh.positions[v], 1.f);
  positions_ = GLBuffer::create();
  glNamedBufferData(positions_.id(), GLsizeiptr(std::max<std::size_t>(nv, 1) * sizeof(glm::vec4)),
                    nv ? p.data() : nullptr, GL_STATIC_DRAW);
  tets_ = GLBuffer::create();
  glNamedBufferData(tets_.id(), GLsizeiptr(std::max<std::size_t>(nc, 1) * sizeof(Tet)),
                    nc ? mesh.tets.data() : nullptr, GL_STATIC_DRAW);
  static_assert(sizeof(Tet) == 16, "tets are uploaded as uvec4");
  if (!subset_) {
    subset_ = GLBuffer::create();
    glNamedBufferData(subset_.id(), 4, nullptr, GL_DYNAMIC_DRAW);
    subsetCapacity_ = 1;
  }
  ensureCapacity(nextPowerOfTwo(std::max<std::size_t>(nc, 1)), std::max<std::size_t>(nc, 1));
}

void BitonicSorter::ensureCapacity(std::size_t padded, std::size_t count) {
  if (!pairs_ || pairCapacity_ < padded) {
    pairs_ = GLBuffer::create();
    glNamedBufferData(pairs_.id(), GLsizeiptr(padded * 2 * sizeof(std::uint32_t)), nullptr,
                      GL_DYNAMIC_COPY);
    pairCapacity_ = padded;
  }
  if (!order_ || orderCapacity_ < count) {
    order_ = GLBuffer::create();
    glNamedBufferData(order_.id(), GLsizeiptr(count * sizeof(std::uint32_t)), nullptr,
                      GL_DYNAMIC_COPY);
    orderCapacity_ = count;
  }
}

int BitonicSorter::runBitonic(std::uint32_t padded) {
  int dispatches = 0;
  const std::uint32_t half = padded / 2;
  auto globalStep = [&](std::uint32_t k, std::uint32_t j) {
    glProgramUniform1ui(global_.id(), global_.uniform("uK"), k);
    glProgramUniform1ui(global_.id(), global_.uniform("uJ"), j);
    glDispatchCompute(groupsFor(half), 1, 1);
    storageBarrier();
    ++dispatches;
  };
  global_.use();
  glProgramUniform1ui(global_.id(), global_.uniform("uHalf"), half);
  if (options_.variant == BitonicVariant::fused) {
    for (std::uint32_t k = 2; k <= padded; k <<= 1) {
      std::uint32_t j = k >> 1;
      while (j > 0) {
        const int logJ = std::bit_width(j) - 1;
        const int m = std::min(kFusedMaxSteps, logJ + 1);
        if (m == 1) {
          global_.use();
          globalStep(k, j);
        } else {
          const Program& p = fused_[m];
          const std::uint32_t threads = padded >> m;
          p.use();
          glProgramUniform1ui(p.id(), p.uniform("uThreads"), threads);
          glProgramUniform1ui(p.id(), p.uniform("uK"), k);
          glProgramUniform1ui(p.id(), p.uniform("uLogS"), static_cast<GLuint>(logJ - (m - 1)));
          glDispatchCompute(groupsFor(threads), 1, 1);
          storageBarrier();
          ++dispatches;
        }
        j >>= m;
      }
    }
    return dispatches;
  }
  if (options_.variant == BitonicVariant::global || padded < kLocalBlock) {
    for (std::uint32_t k = 2; k <= padded; k <<= 1)
      for (std::uint32_t j = k >> 1; j > 0; j >>= 1) globalStep(k, j);
    return dispatches;
  }
  const std::uint32_t blocks = padded / kLocalBlock;
  localPresort_.use();
  glDispatchCompute(blocks, 1, 1);
  storageBarrier();
  ++dispatches;
  for (std::uint32_t k = kLocalBlock << 1; k <= padded; k <<= 1) {
    global_.use();
    for (std::uint32_t j = k >> 1; j >= kLocalBlock; j >>= 1) globalStep(k, j);
    localMerge_.use();
    glProgramUniform1ui(localMerge_.id(), localMerge_.uniform("uK"), k);
    glDispatchCompute(blocks, 1, 1);
    storageBarrier();
    ++dispatches;
  }
  return dispatches;
}

SortResult BitonicSorter::sort(const SortView& view, std::span<const std::uint32_t> cells) {
  if (!mesh_) throw Error("BitonicSorter::sort: prepare() was not called");
  checkCellSubset("BitonicSorter::sort", mesh_->cellCount(), cells);
  const auto t0 = std::chrono::steady_clock::now();
  timings_ = {};
  SortResult r;
  r.exact = false;
  const std::size_t n = cells.empty() ? mesh_->cellCount() : cells.size();
  if (n == 0) return r;
  const auto padded = static_cast<std::uint32_t>(nextPowerOfTwo(n));
  ensureCapacity(padded, n);
  const bool useSubset = !cells.empty();
  if (useSubset) {
    GpuPass pass("bitonic: upload subset", &timings_.upload);
    if (subsetCapacity_ < n) {
      subset_ = GLBuffer::create();
      glNamedBufferData(subset_.id(), GLsizeiptr(n * sizeof(std::uint32_t)), cells.data(),
                        GL_DYNAMIC_DRAW);
      subsetCapacity_ = n;
    } else {
      glNamedBufferSubData(subset_.id(), 0, GLsizeiptr(n * sizeof(std::uint32_t)), cells.data());
    }
  }
  {
    GpuPass pass("bitonic: keys + sort", &timings_.sort);
    const SavedComputeState saved{binding::ssboPositions, binding::ssboTets, binding::ssboScratch,
                                  binding::ssboKeys, binding::ssboOrder};
    bindStorage(binding::ssboPositions, positions_);
    bindStorage(binding::ssboTets, tets_);
    bindStorage(binding::ssboScratch, subset_);
    bindStorage(binding::ssboKeys, pairs_);
    bindStorage(binding::ssboOrder, order_);

    // The eye made local in double; only mesh-sized offsets reach float.
    const LocalView lv = localView(*mesh_, view);
    const GLuint kp = keys_.id();
    glProgramUniform1ui(kp, keys_.uniform("uCount"), static_cast<GLuint>(n));
    glProgramUniform1ui(kp, keys_.uniform("uPadded"), padded);
    glProgramUniform1ui(kp, keys_.uniform("uUseSubset"), useSubset ? 1u : 0u);
    glProgramUniform1ui(kp, keys_.uniform("uParallel"), lv.parallel ? 1u : 0u);
    glProgramUniform3f(kp, keys_.uniform("uEye"), float(lv.eye.x), float(lv.eye.y), float(lv.eye.z));
    glProgramUniform3f(kp, keys_.uniform("uDirection"), float(lv.direction.x),
                       float(lv.direction.y), float(lv.direction.z));
    keys_.use();
    glDispatchCompute(groupsFor(padded), 1, 1);
    storageBarrier();
    timings_.dispatches = 1 + runBitonic(padded);

    const GLuint op = orderProgram_.id();
    glProgramUniform1ui(op, orderProgram_.uniform("uCount"), static_cast<GLuint>(n));
    glProgramUniform1ui(op, orderProgram_.uniform("uUseSubset"), useSubset ? 1u : 0u);
    orderProgram_.use();
    glDispatchCompute(groupsFor(n), 1, 1);
    ++timings_.dispatches;
    // Whoever reads the order next: another shader, a draw (as indices or attributes), or
    // the readback below.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT |
                    GL_ELEMENT_ARRAY_BARRIER_BIT | GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT);
  }
  if (options_.readback) {
    const auto tr = std::chrono::steady_clock::now();
    r.order.resize(n);
    glGetNamedBufferSubData(order_.id(), 0, GLsizeiptr(n * sizeof(std::uint32_t)), r.order.data());
    timings_.readback = std::chrono::duration<double>(std::chrono::steady_clock::now() - tr).count();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  char note[256];
  std::snprintf(note, sizeof note,
                "bitonic (%s): %d dispatches for %zu cells padded to %u; upload %.3f ms, "
                "keys+sort %.3f ms, readback %.3f ms",
                toString(options_.variant).c_str(), timings_.dispatches, n, padded,
                timings_.upload * 1e3, timings_.sort * 1e3, timings_.readback * 1e3);
  r.notes.emplace_back(note);
  return r;
}

}  // namespace ptvr
