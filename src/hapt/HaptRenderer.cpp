#include "hapt/HaptRenderer.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <optional>
#include <map>
#include <span>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "core/Clock.h"
#include "core/Error.h"
#include "render/Counters.h"
#include "gl/Bindings.h"
#include "gl/Context.h"
#include "gl/Debug.h"
#include "gl/FloatFramebuffer.h"
#include "gl/Handles.h"
#include "gl/Program.h"
#include "gl/BufferLimits.h"
#include "hapt/EmptySpaceCulling.h"
#include "hapt/FrustumCulling.h"
#include "hapt/PartialPreintegration.h"
#include "hapt/PreintegrationTable.h"
#include "sort/Sorter.h"
#include "sort/SorterRegistry.h"

namespace ptvr {

namespace {

// An immutable buffer with dynamic updates, at least 16 bytes (0-sized storage is an error).
GLBuffer makeBuffer(const void* data, std::size_t bytes, const char* label) {
  GLBuffer b = GLBuffer::create();
  glNamedBufferStorage(b.id(), GLsizeiptr(std::max<std::size_t>(bytes, 16)), nullptr,
                       GL_DYNAMIC_STORAGE_BIT);
  if (bytes > 0) glNamedBufferSubData(b.id(), 0, GLsizeiptr(bytes), data);
  glObjectLabel(GL_BUFFER, b.id(), -1, label);
  return b;
}

// Bytes of storage GL holds for a buffer (0 for no buffer).
std::size_t bufferBytes(const GLBuffer& b) {
  if (!b) return 0;
  GLint64 size = 0;
  glGetNamedBufferParameteri64v(b.id(), GL_BUFFER_SIZE, &size);
  return std::size_t(size);
}

bool sameView(const SortView& a, const SortView& b) {
  return a.eye == b.eye && a.direction == b.direction && a.parallel == b.parallel;
}

// What the scene asks of the shader beyond the renderer's configuration.
struct SceneVariant {
  int nodeCount = 0;
  int isoCount = 0;     // HAPT_ISO_COUNT; 0: no iso code at all
  bool volume = true;   // false: HAPT_NO_VOLUME
  bool parallel = false;  // HAPT_ORTHOGRAPHIC: parallel projection
  bool unlit = false;     // HAPT_ISO_UNLIT: surfaces without normals (Light::needsNormals)
};

// The shader variant's name (the program cache key, and the note in FrameStats).
std::string variantKey(const SceneVariant& v, const HaptConfig& config) {
  const bool exact = config.interpolation == HaptInterpolation::Exact;
  const bool linear = config.integration == HaptIntegration::Linear;
  const bool table = config.integration == HaptIntegration::PsiTable;
  const bool preint = config.integration == HaptIntegration::Preint;
  return std::to_string(v.nodeCount) + (exact ? " exact" : " hapt") +
         (linear ? " linear" : table ? " table" : preint ? " preint" : " ppi") +
         (v.isoCount > 0 ? " iso " + std::to_string(v.isoCount) + (v.unlit ? " unlit" : "")
                         : std::string()) +
         (v.volume ? "" : " no-volume") + (v.parallel ? " parallel" : " perspective") +
         (config.constantFragment ? " constant-fragment" : "") +
         (config.textureBuffers ? " texture-buffers" : "");
}

// The iso-surfaces as the shaders read them (shaders/hapt_iso.glsl): sorted by value, ties
// in the scene's order (stable), so the fragment stage meets them in ray order.
std::vector<IsoSurface> sortedIsoSurfaces(const std::vector<IsoSurface>& surfaces) {
  std::vector<IsoSurface> sorted = surfaces;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const IsoSurface& a, const IsoSurface& b) { return a.value < b.value; });
  return sorted;
}

}  // namespace

// What derived data was computed from: a mesh (TetMesh::id()), one of its arrays and
// that array's values (PointArray::revision).
struct DataKey {
  std::uint64_t mesh = 0;
  std::size_t array = 0;
  std::uint64_t revision = 0;
  bool operator==(const DataKey&) const = default;
};

struct HaptRenderer::Gpu {
  std::unique_ptr<Context> context;
  GLVertexArray vao;
  GLBuffer positions, tets, transfer;
  // Iso-surfaces only: the vertex gradients (vec4 per vertex) of `gradientKey` (and
  // gradientVertexCount vertices), and the sorted values and colours (std140).
  GLBuffer gradients, iso;
  DataKey gradientKey;
  std::size_t gradientVertexCount = 0;
  std::size_t isoBytes = 0;
  // Two scalar buffers: a new time step (PointArray::revision) goes into the one the last
  // draw did not read; scalarSlot is the current one.
  GLBuffer scalars[2];
  int scalarSlot = 0;
  std::uint64_t revision = 0;
  GLBuffer order;  // the uploaded order; never created when the sorter's order is on the GPU
  GLTexture psiTable;  // created on first use by HaptIntegration::PsiTable
  // HaptConfig::textureBuffers: views of positions, scalars[slot] and tets as texture buffers
  GLTexture positionsTex, scalarsTex, tetsTex;
  // HaptIntegration::Preint: the table of `preintTf` over the range of `preintKey`'s array
  // and the mesh's longest edge (which bounds every segment), rebuilt when any of them
  // changes. The longest edge is measured once per mesh (longestEdgeMesh).
  GLTexture preintTable;
  std::unique_ptr<ppi::PreintegrationTable> preint;
  TransferFunction preintTf;
  DataKey preintKey;
  std::uint64_t longestEdgeMesh = 0;
  double longestEdge = 0;
  std::size_t transferBytes = 0;
  std::map<std::string, Program> programs;  // by variant
  std::unique_ptr<FloatFramebuffer> framebuffer;
  // what is uploaded
  std::uint64_t mesh = 0;  // TetMesh::id() of what is uploaded
  std::size_t array = 0, vertexCount = 0, tetCount = 0;
  std::unique_ptr<Sorter> sorter;
  std::uint64_t sorterMesh = 0;  // TetMesh::id() the sorter was prepared for
  std::size_t sorterTetCount = 0;
  // Empty-space culling: the per-cell ranges of the uploaded mesh and array, and the
  // visible cells under the opacity curve of `visibleTf`; `visibleVersion` changes
  // whenever the visible set (or the mesh) does.
  std::vector<ScalarRange> ranges;
  bool rangesValid = false;
  std::vector<std::uint32_t> visible;
  TransferFunction visibleTf;
  std::vector<float> visibleIso;  // sorted, as the GPU compares them
  bool visibleVolume = true;
  bool visibleValid = false;
  std::uint64_t visibleVersion = 0;
  // Frustum culling: the cell blocks of the uploaded mesh, built on first use.
  CellBlocks blocks;
  bool blocksValid = false;
  // The order the last sort left in the order buffer, for this view and visible set;
  // orderClip is the local-to-clip matrix when frustum culling left cells out (else unset).
  bool orderValid = false;
  SortView orderView;
  std::uint64_t orderVersion = 0;
  std::optional<glm::dmat4> orderClip;
  BufferLimits limits;
  bool limitsKnown = false;

  const Program& program(const SceneVariant& variant, const HaptConfig& config) {
    const bool exact = config.interpolation == HaptInterpolation::Exact;
    const bool linear = config.integration == HaptIntegration::Linear;
    const bool table = config.integration == HaptIntegration::PsiTable;
    const std::string key = variantKey(variant, config);
    auto it = programs.find(key);
    if (it != programs.end()) return it->second;
    ProgramDesc desc;
    desc.vertex = "hapt.vert";
    desc.geometry = "hapt.geom";
    desc.fragment = "hapt.frag";
    desc.defines = {"HAPT_NODE_COUNT " + std::to_string(variant.nodeCount)};
    if (variant.isoCount > 0) desc.defines.push_back("HAPT_ISO_COUNT " + std::to_string(variant.isoCount));
    if (!variant.volume) desc.defines.push_back("HAPT_NO_VOLUME");
    if (variant.parallel) desc.defines.push_back("HAPT_ORTHOGRAPHIC");
    if (variant.unlit) desc.defines.push_back("HAPT_ISO_UNLIT");
    if (exact) desc.defines.push_back("HAPT_EXACT");
    if (linear) desc.defines.push_back("HAPT_INTEGRATE_LINEAR");
    if (table) desc.defines.push_back("HAPT_PSI_TABLE");
    if (config.integration == HaptIntegration::Preint) {
      desc.defines.push_back("HAPT_PREINT_TABLE");
      desc.defines.push_back("HAPT_PREINT_AXIS 2");  // LengthAxis::Log, the table's default
    }
    if (config.constantFragment) desc.defines.push_back("HAPT_CONSTANT_FRAGMENT");
    if (config.textureBuffers) desc.defines.push_back("HAPT_TEXTURE_BUFFERS");
    desc.label = "hapt [" + key + "]";
    return programs.emplace(key, Program::build(desc)).first->second;
  }
};

HaptRenderer::HaptRenderer(HaptConfig config) : config_(std::move(config)), gpu_(new Gpu) {
  // Fail early on a bad sorter name (the message lists the valid ones). A sorter that can
  // leave its order on the GPU (bitonic) does: the draw reads it from the sorter's buffer.
  gpu_->sorter = createGpuResidentSorter(config_.sorter);
  gpu_->context = createHeadlessContext(config_.backend, config_.debug);
  gpu_->vao = GLVertexArray::create();
}

HaptRenderer::~HaptRenderer() {
  if (gpu_ && gpu_->context) {
    gpu_->context->makeCurrent();
    auto context = std::move(gpu_->context);
    gpu_.reset();  // GL objects go while their context is current
  }
}

ImageRGBA HaptRenderer::render(const Scene& scene, FrameStats& stats) {
  if (!scene.mesh) throw Error("HaptRenderer::render: the scene has no mesh");
  const TetMesh& mesh = *scene.mesh;
  if (scene.array >= mesh.arrays.size())
    throw Error("HaptRenderer::render: " + mesh.sourcePath + ": scalar array " +
                std::to_string(scene.array) + " requested, the mesh has " +
                std::to_string(mesh.arrays.size()));
  if (scene.width < 1 || scene.height < 1)
    throw Error("HaptRenderer::render: image size " + std::to_string(scene.width) + "x" +
                std::to_string(scene.height));
  Gpu& gpu = *gpu_;
  gpu.context->makeCurrent();
  DebugGroup frameGroup("hapt: frame");
  if (!gpu.limitsKnown) {
    gpu.limits = queryBufferLimits();
    gpu.limitsKnown = true;
  }

  // --- static data, once per mesh and array -------------------------------------------
  auto t0 = Clock::now();
  std::size_t scalarBytes = 0;
  if (gpu.mesh != mesh.id() || gpu.array != scene.array || gpu.vertexCount != mesh.vertexCount() ||
      gpu.tetCount != mesh.cellCount()) {
    // Every per-vertex and per-cell array is one shader storage block: a mesh that does
    // not fit is an Error naming the buffer and the limit before anything is uploaded.
    const std::string where = "HaptRenderer: " + (mesh.sourcePath.empty() ? std::string("<memory>") : mesh.sourcePath);
    const std::size_t nv = mesh.vertexCount(), nc = mesh.cellCount();
    const std::size_t ssbo = gpu.limits.maxShaderStorageBlockSize;
    checkBufferFits(where + ": the positions buffer (" + std::to_string(nv) + " vertices x 16 bytes)",
                    bufferBytes(nv, 16), ssbo);
    checkBufferFits(where + ": the tetrahedra buffer (" + std::to_string(nc) + " cells x 16 bytes)",
                    bufferBytes(nc, 16), ssbo);
    checkBufferFits(where + ": the order buffer (" + std::to_string(nc) + " cells x 4 bytes)",
                    bufferBytes(nc, 4), ssbo);
    if (nc > std::size_t(std::numeric_limits<GLsizei>::max()))
      throw Error(where + ": " + std::to_string(nc) + " cells: one draw call takes at most " +
                  std::to_string(std::numeric_limits<GLsizei>::max()));
    std::vector<glm::vec4> positions(mesh.vertexCount());
    for (std::size_t v = 0; v < positions.size(); ++v) positions[v] = glm::vec4(mesh.positions[v], 1.f);
    gpu.positions = makeBuffer(positions.data(), positions.size() * sizeof(glm::vec4),
                               "hapt positions");
    const auto& values = mesh.arrays[scene.array].values;
    for (int k = 0; k < 2; ++k)
      gpu.scalars[k] = makeBuffer(k == 0 ? values.data() : nullptr, values.size() * sizeof(float),
                                  k == 0 ? "hapt scalars 0" : "hapt scalars 1");
    gpu.scalarSlot = 0;
    gpu.revision = mesh.arrays[scene.array].revision;
    scalarBytes = values.size() * sizeof(float);
    static_assert(sizeof(Tet) == 16, "tets are uploaded as uvec4");
    gpu.tets = makeBuffer(mesh.tets.data(), mesh.tets.size() * sizeof(Tet), "hapt tets");
    if (!gpu.sorter->onGpu())
      gpu.order = makeBuffer(nullptr, mesh.tets.size() * sizeof(std::uint32_t), "hapt order");
    gpu.mesh = mesh.id();
    gpu.array = scene.array;
    gpu.vertexCount = mesh.vertexCount();
    gpu.tetCount = mesh.cellCount();
    gpu.rangesValid = gpu.visibleValid = gpu.orderValid = gpu.blocksValid = false;
    ++gpu.visibleVersion;
  } else if (gpu.revision != mesh.arrays[scene.array].revision) {
    // Same mesh and array, new values (a time step): only the scalars go up, into the
    // buffer the last draw did not read, so the upload need not wait for that draw. The
    // per-cell ranges are stale; the visible set is recomputed and, when it comes out the
    // same, the last order stays valid.
    const auto& values = mesh.arrays[scene.array].values;
    gpu.scalarSlot ^= 1;
    glNamedBufferSubData(gpu.scalars[gpu.scalarSlot].id(), 0,
                         GLsizeiptr(values.size() * sizeof(float)), values.data());
    gpu.revision = mesh.arrays[scene.array].revision;
    scalarBytes = values.size() * sizeof(float);
    gpu.rangesValid = gpu.visibleValid = false;
  }
  stats.setCounter(counter::kScalarBytesUploaded, double(scalarBytes));

  // transfer function: std140 arrays of vec4 (x, τ, 0, 0) and (r, g, b, 0); the node
  // count is compiled into the shader variant. An empty one is one transparent node.
  std::vector<TransferFunction::Node> nodes = scene.tf.nodes();
  if (nodes.empty()) nodes.push_back({0.0, glm::dvec3(0.0), 0.0});
  const int nodeCount = int(nodes.size());
  const std::size_t transferBytes = std::size_t(nodeCount) * 2 * sizeof(glm::vec4);
  const std::size_t maxBlock = gpu.limits.maxUniformBlockSize;
  if (transferBytes > maxBlock)
    throw Error("HaptRenderer::render: the transfer function has " + std::to_string(nodes.size()) +
                " nodes; this GL allows " + std::to_string(maxBlock / 32));
  std::vector<glm::vec4> transfer(std::size_t(nodeCount) * 2, glm::vec4(0.f));
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    transfer[i] = glm::vec4(float(nodes[i].x), float(nodes[i].opacity / scene.tf.unitDistance()),
                            0.f, 0.f);
    transfer[std::size_t(nodeCount) + i] = glm::vec4(glm::vec3(nodes[i].rgb), 0.f);
  }
  if (gpu.transferBytes != transferBytes) {
    gpu.transfer = makeBuffer(nullptr, transferBytes, "hapt transfer function");
    gpu.transferBytes = transferBytes;
  }
  glNamedBufferSubData(gpu.transfer.id(), 0, GLsizeiptr(transferBytes), transfer.data());

  // iso-surfaces: gradients once per mesh, array and revision; values and colours per
  // frame (std140 arrays of vec4 (v, 0, 0, 0) and (r, g, b, opacity), count in the variant)
  const std::vector<IsoSurface> iso = sortedIsoSurfaces(scene.isoSurfaces);
  const bool normals = !iso.empty() && scene.light.needsNormals();
  const SceneVariant variant{nodeCount, int(iso.size()), scene.volume, scene.camera.parallel,
                             !iso.empty() && !normals};
  std::size_t gradientBytes = 0;
  if (normals) {
    const DataKey key{mesh.id(), scene.array, mesh.arrays[scene.array].revision};
    if (!gpu.gradients || gpu.gradientKey != key || gpu.gradientVertexCount != mesh.vertexCount()) {
      const std::vector<glm::vec3>& g = mesh.vertexGradients(scene.array);
      std::vector<glm::vec4> padded(g.size());
      for (std::size_t v = 0; v < g.size(); ++v) padded[v] = glm::vec4(g[v], 0.f);
      gradientBytes = padded.size() * sizeof(glm::vec4);
      if (gpu.gradients && bufferBytes(gpu.gradients) == std::max<std::size_t>(gradientBytes, 16))
        glNamedBufferSubData(gpu.gradients.id(), 0, GLsizeiptr(gradientBytes), padded.data());
      else {
        checkBufferFits("HaptRenderer: " + mesh.sourcePath + ": the gradient buffer (" +
                            std::to_string(mesh.vertexCount()) + " vertices x 16 bytes)",
                        gradientBytes, gpu.limits.maxShaderStorageBlockSize);
        gpu.gradients = makeBuffer(padded.data(), gradientBytes, "hapt gradients");
      }
      gpu.gradientKey = key;
      gpu.gradientVertexCount = mesh.vertexCount();
    }
  }
  if (!iso.empty()) {
    const std::size_t isoBytes = iso.size() * 2 * sizeof(glm::vec4);
    if (isoBytes > maxBlock)
      throw Error("HaptRenderer::render: --iso: " + std::to_string(iso.size()) +
                  " iso-surfaces; this GL allows " + std::to_string(maxBlock / 32));
    std::vector<glm::vec4> table(iso.size() * 2, glm::vec4(0.f));
    for (std::size_t i = 0; i < iso.size(); ++i) {
      table[i] = glm::vec4(float(iso[i].value), 0.f, 0.f, 0.f);
      table[iso.size() + i] = glm::vec4(glm::vec3(iso[i].color), float(iso[i].opacity));
    }
    if (gpu.isoBytes != isoBytes) {
      gpu.iso = makeBuffer(nullptr, isoBytes, "hapt iso-surfaces");
      gpu.isoBytes = isoBytes;
    }
    glNamedBufferSubData(gpu.iso.id(), 0, GLsizeiptr(isoBytes), table.data());
  }
  stats.setCounter(counter::kIsoSurfaces, double(iso.size()));
  stats.setCounter(counter::kGradientBytesUploaded, double(gradientBytes));
  stats.addPhase("upload", secondsSince(t0));

  // --- empty-space culling: O(cells) when the mesh, array, opacity curve, iso-values or
  // the volume switch changed ------------------------------------------------------------
  t0 = Clock::now();
  std::span<const std::uint32_t> subset;  // the cells to sort; empty: all of them
  std::size_t drawCount = mesh.cellCount();
  if (config_.cull) {
    if (!gpu.rangesValid) {
      gpu.ranges = cellScalarRanges(mesh, mesh.arrays[scene.array].values);
      gpu.rangesValid = true;
    }
    std::vector<float> isoValues(iso.size());
    for (std::size_t i = 0; i < iso.size(); ++i) isoValues[i] = float(iso[i].value);
    if (!gpu.visibleValid || !sameOpacityCurve(gpu.visibleTf, scene.tf) ||
        gpu.visibleIso != isoValues || gpu.visibleVolume != scene.volume) {
      std::vector<std::uint32_t> visible = visibleCells(scene.tf, gpu.ranges, isoValues, scene.volume);
      // A change that leaves the same cells visible keeps the last order usable.
      if (!gpu.visibleValid || visible != gpu.visible) {
        gpu.visible = std::move(visible);
        ++gpu.visibleVersion;
      }
      gpu.visibleTf = scene.tf;
      gpu.visibleIso = std::move(isoValues);
      gpu.visibleVolume = scene.volume;
      gpu.visibleValid = true;
    }
    drawCount = gpu.visible.size();
    if (drawCount < mesh.cellCount()) subset = gpu.visible;
  }
  const std::size_t emptyCulled = mesh.cellCount() - drawCount;
  // Frustum culling of cell blocks (hapt/FrustumCulling.h), per view: O(blocks), plus
  // O(cells kept) when some block is outside.
  const glm::dmat4 modelView =
      scene.camera.viewMatrix() * glm::translate(glm::dmat4(1.0), mesh.origin);
  const glm::dmat4 projectionD =
      scene.camera.projectionMatrix(double(scene.width) / double(scene.height));
  std::vector<std::uint32_t> inView;
  std::optional<glm::dmat4> frustumClip;
  if (config_.cull && drawCount > 0) {
    if (!gpu.blocksValid) {
      gpu.blocks = buildCellBlocks(mesh);
      gpu.blocksValid = true;
    }
    const glm::dmat4 localToClip = projectionD * modelView;
    const FrustumSelection selection = selectBlocks(gpu.blocks, clipPlanes(localToClip));
    if (selection.blocksOutside > 0) {
      inView = cellsInFrustum(gpu.blocks, selection, subset, mesh.cellCount());
      drawCount = inView.size();
      subset = inView;
      frustumClip = localToClip;
    }
  }
  // A sorter that orders through shared faces (MPVONC, Sorter::ordersThroughNeighbors)
  // sorts every cell, the culled ones included, and the culled ones are dropped from its
  // order afterwards: the drawn cells then keep exactly the order they have without
  // culling (on a non-convex mesh a subset would change which cells start the sort, and
  // so the heuristic order across gaps). Key sorters sort `subset` itself.
  const bool filterAfterSort = gpu.sorter->ordersThroughNeighbors() && drawCount < mesh.cellCount();
  const std::span<const std::uint32_t> sortSet =
      filterAfterSort ? std::span<const std::uint32_t>() : subset;
  stats.setCounter(counter::kCellsCulled, double(emptyCulled));
  stats.setCounter(counter::kCellsOutsideView, double(mesh.cellCount() - emptyCulled - drawCount));
  stats.setCounter(counter::kCellsDrawn, double(drawCount));
  stats.addPhase("cull", secondsSince(t0));

  // --- sort -----------------------------------------------------------------------------
  t0 = Clock::now();
  // The sorter lives as long as the renderer; its view-independent work is redone only
  // for a new mesh.
  const bool prepare = gpu.sorterMesh != mesh.id() || gpu.sorterTetCount != mesh.cellCount();
  if (prepare) {
    gpu.sorter->prepare(mesh);
    gpu.sorterMesh = mesh.id();
    gpu.sorterTetCount = mesh.cellCount();
    gpu.orderValid = false;
  }
  const SortView view = sortViewFrom(scene.camera);
  // The order in the buffer is still right when neither the view nor the visible set
  // changed; with nothing visible there is nothing to sort.
  // With frustum culling the sorted set also depends on the projection (zoom, aspect,
  // clipping range), which SortView does not hold: compare the clip matrix too.
  const bool reuse = gpu.orderValid && gpu.orderVersion == gpu.visibleVersion &&
                     sameView(gpu.orderView, view) && gpu.orderClip == frustumClip;
  const bool skipSort = reuse || drawCount == 0;
  std::size_t uploadedBytes = 0;
  if (!skipSort) {
    SortResult sorted = gpu.sorter->sort(view, sortSet);
    if (filterAfterSort) {
      if (gpu.sorter->onGpu())
        throw Error("HaptRenderer::render: --sorter " + config_.sorter +
                    " orders through neighbours on the GPU; its order cannot be filtered");
      std::vector<std::uint8_t> drawn(mesh.cellCount(), 0);
      for (const std::uint32_t c : subset) drawn[c] = 1;
      std::erase_if(sorted.order, [&](std::uint32_t c) { return !drawn[c]; });
      stats.notes.push_back("sort: " + gpu.sorter->name() + " ordered all " +
                            std::to_string(mesh.cellCount()) +
                            " cells and the culled ones were dropped from the order, so that "
                            "culling leaves the order of the drawn cells as it is");
    }
    stats.setCounter(counter::kCellsSorted, double(filterAfterSort ? mesh.cellCount() : drawCount));
    if (gpu.sorter->onGpu()) {
      if (gpu.sorter->glOrderBuffer() == 0)
        throw Error("HaptRenderer::render: --sorter " + config_.sorter +
                    " keeps its order on the GPU but has no order buffer");
    } else {
      if (sorted.order.size() != drawCount)
        throw Error("HaptRenderer::render: --sorter " + config_.sorter + " returned " +
                    std::to_string(sorted.order.size()) + " cells of " +
                    std::to_string(drawCount));
      uploadedBytes = sorted.order.size() * sizeof(std::uint32_t);
      glNamedBufferSubData(gpu.order.id(), 0, GLsizeiptr(uploadedBytes), sorted.order.data());
    }
    for (const auto& note : sorted.notes) stats.notes.push_back("sorter: " + note);
    gpu.orderValid = true;
    gpu.orderView = view;
    gpu.orderVersion = gpu.visibleVersion;
    gpu.orderClip = frustumClip;
  }
  // The buffer the draw reads the order from: the sorter's own (bitonic, no CPU round
  // trip; sort() ends with the barrier that makes it visible to the draw, and the buffer
  // holds the last order until the next sort) or ours.
  const GLuint orderBuffer = gpu.sorter->onGpu() ? gpu.sorter->glOrderBuffer() : gpu.order.id();
  if (gpu.sorter->onGpu())
    stats.notes.push_back("sorter: " + gpu.sorter->name() + ": order stays on the GPU");
  if (reuse) stats.notes.push_back("sort skipped: view and visible cells unchanged");
  else if (drawCount == 0 && mesh.cellCount() > 0)
    stats.notes.push_back("sort skipped: every cell is culled");
  stats.setCounter(counter::kSorterPrepares, prepare ? 1.0 : 0.0);
  stats.setCounter(counter::kOrderBytesUploaded, double(uploadedBytes));
  stats.setCounter(counter::kSortSkipped, skipSort ? 1.0 : 0.0);
  stats.addPhase("sort", secondsSince(t0));

  // --- draw -----------------------------------------------------------------------------
  t0 = Clock::now();
  if (!gpu.framebuffer || gpu.framebuffer->width() != scene.width ||
      gpu.framebuffer->height() != scene.height)
    gpu.framebuffer = std::make_unique<FloatFramebuffer>(scene.width, scene.height);
  gpu.framebuffer->bind();
  gpu.framebuffer->clear(glm::vec4(0.f));

  const Camera& camera = scene.camera;
  // Camera-relative: view × translate(origin) in double, so the float matrix maps the
  // small mesh-local offsets straight to eye space.
  const glm::mat4 mv(modelView);
  const glm::mat4 projection(projectionD);
  // The pixel's ray in eye space, xy = gl_FragCoord.xy·scale + offset (hapt.frag): at
  // depth 1 under perspective, on the camera plane when parallel; both are ndc / diag(P).
  const glm::vec2 rayScale(2.0 / (double(scene.width) * projectionD[0][0]),
                           2.0 / (double(scene.height) * projectionD[1][1]));
  const glm::vec2 rayOffset(-1.0 / projectionD[0][0], -1.0 / projectionD[1][1]);
  const Program& program = gpu.program(variant, config_);
  stats.notes.push_back("shader variant: hapt [" + variantKey(variant, config_) + "]");
  if (frustumClip)
    stats.notes.push_back("cull: " + std::to_string(mesh.cellCount() - emptyCulled - drawCount) +
                          " cells lie in blocks outside the view frustum");
  if (config_.cull)
    stats.notes.push_back("cull: " + std::to_string(emptyCulled) + " of " +
                          std::to_string(mesh.cellCount()) +
                          (iso.empty() ? std::string(" cells have zero opacity over their scalar range")
                           : scene.volume ? std::string(" cells have zero opacity and no iso-value over their scalar range")
                                          : std::string(" cells hold no iso-value (volume off)")));
  program.use();
  glProgramUniformMatrix4fv(program.id(), program.uniform("uModelView"), 1, GL_FALSE,
                            glm::value_ptr(mv));
  glProgramUniformMatrix4fv(program.id(), program.uniform("uProjection"), 1, GL_FALSE,
                            glm::value_ptr(projection));
  glProgramUniform1f(program.id(), program.uniform("uNear"), float(camera.nearClip));
  glProgramUniform1f(program.id(), program.uniform("uFar"), float(camera.farClip));
  glProgramUniform2f(program.id(), program.uniform("uRayScale"), rayScale.x, rayScale.y);
  glProgramUniform2f(program.id(), program.uniform("uRayOffset"), rayOffset.x, rayOffset.y);

  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboPositions, gpu.positions.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboScalars,
                   gpu.scalars[gpu.scalarSlot].id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboTets, gpu.tets.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboOrder, orderBuffer);
  glBindBufferBase(GL_UNIFORM_BUFFER, binding::uboParams, gpu.transfer.id());
  if (!iso.empty()) {
    if (normals)
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboGradients, gpu.gradients.id());
    glBindBufferBase(GL_UNIFORM_BUFFER, binding::uboIso, gpu.iso.id());
    const Light& light = scene.light;
    glProgramUniform4f(program.id(), program.uniform("uIsoMaterial"), float(light.ambient),
                       float(light.diffuse), float(light.specular), float(light.shininess));
    // A point light goes to eye space in double (world coordinates may be large); the
    // headlight is at the eye (hapt.frag says how, for both projections).
    const glm::dvec4 lightEye = camera.viewMatrix() * glm::dvec4(light.position, 1.0);
    glProgramUniform4f(program.id(), program.uniform("uIsoLight"), float(lightEye.x),
                       float(lightEye.y), float(lightEye.z), light.headlight ? 0.f : 1.f);
  }
  if (config_.textureBuffers) {
    const std::size_t texels = gpu.limits.maxTextureBufferSize;
    if (texels > 0 && (mesh.vertexCount() > texels || mesh.cellCount() > texels))
      throw Error("HaptRenderer: " + mesh.sourcePath + ": " + std::to_string(mesh.cellCount()) +
                  " cells exceed GL_MAX_TEXTURE_BUFFER_SIZE = " + std::to_string(texels) + " texels");
    auto texelView = [](GLTexture& tex, GLenum format, const GLBuffer& buffer) {
      if (!tex) tex = GLTexture::create(GL_TEXTURE_BUFFER);
      glTextureBuffer(tex.id(), format, buffer.id());
    };
    texelView(gpu.positionsTex, GL_RGBA32F, gpu.positions);
    texelView(gpu.scalarsTex, GL_R32F, gpu.scalars[gpu.scalarSlot]);
    texelView(gpu.tetsTex, GL_RGBA32UI, gpu.tets);
    glBindTextureUnit(binding::texPositions, gpu.positionsTex.id());
    glBindTextureUnit(binding::texScalars, gpu.scalarsTex.id());
    glBindTextureUnit(binding::texTets, gpu.tetsTex.id());
  }
  if (config_.integration == HaptIntegration::PsiTable) {
    if (!gpu.psiTable) {
      const ppi::PsiTable table(512);
      gpu.psiTable = GLTexture::create(GL_TEXTURE_2D);
      glTextureStorage2D(gpu.psiTable.id(), 1, GL_R32F, table.size(), table.size());
      glTextureSubImage2D(gpu.psiTable.id(), 0, 0, 0, table.size(), table.size(), GL_RED, GL_FLOAT,
                          table.values().data());
      glTextureParameteri(gpu.psiTable.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTextureParameteri(gpu.psiTable.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTextureParameteri(gpu.psiTable.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTextureParameteri(gpu.psiTable.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      glObjectLabel(GL_TEXTURE, gpu.psiTable.id(), -1, "hapt psi table");
    }
    glBindTextureUnit(binding::texPsi, gpu.psiTable.id());
  }
  if (config_.integration == HaptIntegration::Preint) {
    const DataKey key{mesh.id(), scene.array, mesh.arrays[scene.array].revision};
    const bool sameTf = gpu.preint && gpu.preintTf.nodes().size() == scene.tf.nodes().size() &&
                        gpu.preintTf.unitDistance() == scene.tf.unitDistance() &&
                        std::equal(scene.tf.nodes().begin(), scene.tf.nodes().end(),
                                   gpu.preintTf.nodes().begin(), [](const auto& a, const auto& b) {
                                     return a.x == b.x && a.rgb == b.rgb && a.opacity == b.opacity;
                                   });
    if (!sameTf || gpu.preintKey != key) {
      const auto t1 = Clock::now();
      // The data's range (clamping a scalar onto a narrower table would change the
      // segment) and the longest edge (the longest segment through any tet).
      const bool noValues = mesh.arrays[scene.array].values.empty();
      const ScalarRange range = mesh.range(scene.array);
      double smin = noValues ? 0.0 : double(range.lo);
      double smax = noValues ? 1.0 : double(range.hi);
      if (!(smax > smin)) smax = smin + 1.0;
      if (gpu.longestEdgeMesh != mesh.id()) {
        double longest = 0.0;
        for (const Tet& t : mesh.tets)
          for (int a = 0; a < 4; ++a)
            for (int b = a + 1; b < 4; ++b)
              longest = std::max(longest, double(glm::distance(mesh.positions[t[a]], mesh.positions[t[b]])));
        gpu.longestEdge = longest;
        gpu.longestEdgeMesh = mesh.id();
      }
      gpu.preint = std::make_unique<ppi::PreintegrationTable>(scene.tf, smin, smax,
                                                              std::max(gpu.longestEdge, 1e-30));
      const ppi::PreintegrationTable& t = *gpu.preint;
      if (!gpu.preintTable) {
        gpu.preintTable = GLTexture::create(GL_TEXTURE_3D);
        glTextureStorage3D(gpu.preintTable.id(), 1, GL_RGBA32F, t.scalarSamples(), t.scalarSamples(),
                           t.lengthSamples());
        glTextureParameteri(gpu.preintTable.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(gpu.preintTable.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
          glTextureParameteri(gpu.preintTable.id(), wrap, GL_CLAMP_TO_EDGE);
        glObjectLabel(GL_TEXTURE, gpu.preintTable.id(), -1, "hapt preintegration table");
      }
      glTextureSubImage3D(gpu.preintTable.id(), 0, 0, 0, 0, t.scalarSamples(), t.scalarSamples(),
                          t.lengthSamples(), GL_RGBA, GL_FLOAT, t.texels().data());
      gpu.preintTf = scene.tf;
      gpu.preintKey = key;
      stats.addPhase("preint table", secondsSince(t1));
      stats.notes.push_back("preint table: " + std::to_string(t.scalarSamples()) + "x" +
                            std::to_string(t.scalarSamples()) + "x" +
                            std::to_string(t.lengthSamples()) + " RGBA32F rebuilt in " +
                            std::to_string(t.buildSeconds()) + " s");
    }
    const glm::vec4 axes = gpu.preint->shaderAxes();
    glProgramUniform4fv(program.id(), program.uniform("uPreintAxes"), 1, glm::value_ptr(axes));
    glBindTextureUnit(binding::texPreint, gpu.preintTable.id());
  }

  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied back-to-front `over`
  glBindVertexArray(gpu.vao.id());
  {
    DebugGroup drawGroup("hapt: project + integrate");
    if (drawCount > 0) glDrawArrays(GL_POINTS, 0, GLsizei(drawCount));
    glFinish();
  }
  glDisable(GL_BLEND);
  stats.addPhase("draw", secondsSince(t0));

  t0 = Clock::now();
  ImageRGBA image = gpu.framebuffer->readback();
  stats.addPhase("readback", secondsSince(t0));
  stats.setCounter(counter::kTets, double(mesh.cellCount()));
  // GPU memory this renderer holds: its buffers, the float framebuffer, the Psi table (not
  // the sorter's buffers).
  std::size_t gpuBytes = bufferBytes(gpu.positions) + bufferBytes(gpu.scalars[0]) +
                         bufferBytes(gpu.scalars[1]) +
                         bufferBytes(gpu.tets) + bufferBytes(gpu.order) + bufferBytes(gpu.transfer) +
                         bufferBytes(gpu.gradients) + bufferBytes(gpu.iso);
  gpuBytes += std::size_t(scene.width) * std::size_t(scene.height) *
              (gpu.framebuffer->format() == FloatFormat::RGBA32F ? 16u : 8u);
  if (gpu.psiTable) gpuBytes += std::size_t(512) * 512 * sizeof(float);
  if (gpu.preint) gpuBytes += gpu.preint->bytes();
  stats.setCounter(counter::kGpuBytes, double(gpuBytes));
  return image;
}

}  // namespace ptvr
