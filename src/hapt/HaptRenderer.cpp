#include "hapt/HaptRenderer.h"

#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include "core/Error.h"
#include "gl/Bindings.h"
#include "gl/BufferLimits.h"
#include "gl/Context.h"
#include "gl/Debug.h"
#include "gl/FloatFramebuffer.h"
#include "gl/Handles.h"
#include "hapt/CellProjection.h"
#include "hapt/HaptDraw.h"
#include "hapt/HaptVariant.h"
#include "integration/PreintegrationTable.h"
#include "render/Counters.h"
#include "sort/Sorter.h"
#include "stages/IntegrationTables.h"
#include "stages/MeshUpload.h"
#include "stages/OrderStage.h"
#include "stages/Phase.h"
#include "stages/ProgramCache.h"
#include "stages/SceneUniforms.h"
#include "stages/VisibleSet.h"

namespace ptvr {

namespace {

const StageOwner kOwner{"HaptRenderer", "hapt"};

void checkScene(const Scene& scene) {
  if (!scene.mesh) throw Error("HaptRenderer::render: the scene has no mesh");
  const TetMesh& mesh = *scene.mesh;
  if (scene.array >= mesh.arrays.size())
    throw Error("HaptRenderer::render: " + mesh.sourcePath + ": scalar array " +
                std::to_string(scene.array) + " requested, the mesh has " +
                std::to_string(mesh.arrays.size()));
  if (scene.width < 1 || scene.height < 1)
    throw Error("HaptRenderer::render: image size " + std::to_string(scene.width) + "x" +
                std::to_string(scene.height));
}

// What one frame's draw reads, besides the stages' buffers.
struct Frame {
  const Scene& scene;
  glm::dmat4 modelView;   // mesh-local offsets to eye space (camera-relative, in double)
  glm::dmat4 projection;  // eye to clip space
  SceneVariant variant;
  bool normals = false;   // lit iso-surfaces: the gradients are bound
  std::size_t count = 0;  // cells to draw
  GLuint order = 0;       // the buffer holding their back-to-front order
};

}  // namespace

// The renderer's GL state: its context, the stages and what the draw holds.
struct HaptRenderer::Gpu {
  explicit Gpu(const HaptConfig& config);

  // Uploads the mesh, the transfer function, the iso-surfaces and (lit) the gradients;
  // returns the transfer function's node count.
  int upload(const Scene& scene, std::span<const IsoSurface> iso, bool normals, FrameStats& stats);
  // Returns the seconds spent projecting cells apart from the draw ("--projection
  // compute|cpu"; 0 for gs, whose geometry stage projects within the draw).
  double draw(const HaptConfig& config, const Frame& frame, FrameStats& stats);
  double drawProjected(const HaptConfig& config, const Frame& frame, const Program& cells);
  // GPU memory this renderer holds: the stages' buffers and tables and the float
  // framebuffer (not the sorter's buffers).
  std::size_t bytes() const;

  // First: a bad sorter name fails (listing the valid ones) before a context is made.
  OrderStage ordering;
  std::unique_ptr<Context> context;
  BufferLimits limits;
  MeshUpload meshUpload{kOwner};
  SceneUniforms sceneUniforms{kOwner};
  VisibleSet visibleSet;
  IntegrationTables tables{kOwner};
  CellProjection cellProjection{kOwner};
  ProgramCache programs;
  GLVertexArray vao;
  TexelViews texels;  // HaptConfig::textureBuffers only
  std::unique_ptr<FloatFramebuffer> framebuffer;
};

HaptRenderer::Gpu::Gpu(const HaptConfig& config)
    : ordering(kOwner, config.sorter),
      context(createHeadlessContext(config.backend, config.debug)),
      limits(queryBufferLimits()),
      visibleSet(config.cull),
      vao(GLVertexArray::create()) {}

int HaptRenderer::Gpu::upload(const Scene& scene, std::span<const IsoSurface> iso, bool normals,
                              FrameStats& stats) {
  const TetMesh& mesh = *scene.mesh;
  if (meshUpload.stale(mesh, scene.array)) {
    // Every per-vertex and per-cell array is one shader storage block: a mesh that does
    // not fit is an Error naming the buffer and the limit before anything is uploaded.
    const std::string where = kOwner.where(mesh);
    const std::size_t nc = mesh.cellCount();
    meshUpload.checkFits(mesh, limits);
    OrderStage::checkFits(where, nc, limits);
    if (nc > std::size_t(std::numeric_limits<GLsizei>::max()))
      throw Error(where + ": " + std::to_string(nc) + " cells: one draw call takes at most " +
                  std::to_string(std::numeric_limits<GLsizei>::max()));
  }
  meshUpload.update(mesh, scene.array, limits, stats);
  const int nodeCount = sceneUniforms.uploadTransferFunction(scene.tf, limits);
  sceneUniforms.uploadIsoSurfaces(iso, limits, stats);
  meshUpload.updateGradients(mesh, scene.array, normals, limits, stats);
  return nodeCount;
}

double HaptRenderer::Gpu::draw(const HaptConfig& config, const Frame& frame, FrameStats& stats) {
  const Scene& scene = frame.scene;
  const TetMesh& mesh = *scene.mesh;
  if (!framebuffer || framebuffer->width() != scene.width || framebuffer->height() != scene.height)
    framebuffer = std::make_unique<FloatFramebuffer>(scene.width, scene.height);
  framebuffer->bind();
  framebuffer->clear(glm::vec4(0.f));

  // program: built on the variant's first frame
  const std::string variant = variantKey(frame.variant, config);
  const Program& program = programs.get(variant, [&] { return haptProgramDesc(frame.variant, config); });
  stats.notes.push_back("shader variant: hapt [" + variant + "]");
  stats.notes.push_back("gl device: " + context->description());  // tools/gpu-bench.sh reads it
  visibleSet.addNotes(stats);
  program.use();
  setCameraUniforms(program, scene, frame.modelView, frame.projection);

  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboPositions, meshUpload.positions().id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboScalars, meshUpload.scalars().id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboTets, meshUpload.cells().id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboOrder, frame.order);
  glBindBufferBase(GL_UNIFORM_BUFFER, binding::uboParams, sceneUniforms.transferFunction().id());
  if (frame.variant.isoCount > 0) {
    if (frame.normals)
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboGradients, meshUpload.gradients().id());
    glBindBufferBase(GL_UNIFORM_BUFFER, binding::uboIso, sceneUniforms.isoSurfaces().id());
    setIsoUniforms(program, scene);
  }
  if (config.textureBuffers) {
    const std::size_t maxTexels = limits.maxTextureBufferSize;
    if (maxTexels > 0 && (mesh.vertexCount() > maxTexels || mesh.cellCount() > maxTexels))
      throw Error("HaptRenderer: " + mesh.sourcePath + ": " + std::to_string(mesh.cellCount()) +
                  " cells exceed GL_MAX_TEXTURE_BUFFER_SIZE = " + std::to_string(maxTexels) + " texels");
    texels.bind(meshUpload);
  }

  // integration tables: the Ψ table made once, the pre-integration table per transfer function
  if (config.integration == HaptIntegration::PsiTable)
    glBindTextureUnit(binding::texPsi, tables.psi().id());
  if (config.integration == HaptIntegration::Preint || config.integration == HaptIntegration::PreintWhole) {
    const ppi::ScalarAxis axis =
        config.integration == HaptIntegration::Preint ? ppi::ScalarAxis::Adapted : ppi::ScalarAxis::Uniform;
    const int slots = ppi::PreintegrationTable::shaderKnotSlots(frame.variant.nodeCount);
    // A frame that may lag draws with the last table; one whose knots this variant cannot
    // hold (the function lost nodes), or an adapted table under preint-whole's uniform
    // reading, waits for the current one instead.
    const auto usable = [&](const IntegrationTables::Preintegration& t) {
      return int(t.table.knots().size()) <= slots && (axis == ppi::ScalarAxis::Adapted || t.table.knots().size() == 2);
    };
    const IntegrationTables::Preintegration last =
        tables.preintegration(mesh, scene.array, scene.tf, axis, stats, scene.interactive);
    const IntegrationTables::Preintegration table =
        usable(last) ? last : tables.preintegration(mesh, scene.array, scene.tf, axis, stats, false);
    const glm::vec4 axes = table.table.shaderAxes();
    glProgramUniform4fv(program.id(), program.uniform("uPreintAxes"), 1, glm::value_ptr(axes));
    const std::vector<glm::vec2> knots = table.table.shaderKnots(slots);
    glProgramUniform2fv(program.id(), program.uniform("uPreintKnots"), slots, &knots[0].x);
    glBindTextureUnit(binding::texPreint, table.texture.id());
  }

  if (config.projection == HaptProjection::Gs) {
    drawCells(vao, frame.count);
    return 0.0;
  }
  return drawProjected(config, frame, program);
}

double HaptRenderer::Gpu::drawProjected(const HaptConfig& config, const Frame& frame,
                                        const Program& cells) {
  const Scene& scene = frame.scene;
  const TetMesh& mesh = *scene.mesh;
  CellProjection::Pass pass;
  pass.path = config.projection;
  pass.cells = &cells;
  pass.order = frame.order;
  pass.count = frame.count;
  pass.chunkCells = config.projectionChunkCells;
  pass.indexed = config.indexedCorners;
  pass.iso = frame.variant.isoCount > 0;
  pass.normals = frame.normals;
  if (config.projection == HaptProjection::Compute) {
    const std::string variant = variantKey(frame.variant, config);
    const Program& project = programs.get(
        "project " + variant, [&] { return haptProjectProgramDesc(frame.variant, config); });
    setCameraUniforms(project, scene, frame.modelView, frame.projection);
    pass.project = &project;
  } else {
    pass.mesh = {.positions = mesh.positions,
                 .cells = mesh.tets,
                 .scalars = mesh.arrays[scene.array].values,
                 .gradients = frame.normals ? std::span<const glm::vec3>(mesh.vertexGradients(scene.array))
                                            : std::span<const glm::vec3>()};
    pass.view = {.modelView = glm::mat4(frame.modelView),
                 .perspective = !scene.camera.parallel,
                 .nearClip = float(scene.camera.nearClip),
                 .farClip = float(scene.camera.farClip),
                 .rayScale = pixelRayScale(scene, frame.projection),
                 .iso = pass.iso,
                 .normals = pass.normals};
  }
  OverBlending blending;
  return cellProjection.draw(pass, vao, limits);
}

std::size_t HaptRenderer::Gpu::bytes() const {
  const std::size_t pixels = std::size_t(framebuffer->width()) * std::size_t(framebuffer->height());
  return meshUpload.bytes() + ordering.bytes() + sceneUniforms.bytes() + tables.bytes() +
         cellProjection.bytes() +
         pixels * (framebuffer->format() == FloatFormat::RGBA32F ? 16u : 8u);
}

HaptRenderer::HaptRenderer(HaptConfig config)
    : config_(std::move(config)), gpu_(std::make_unique<Gpu>(config_)) {}

HaptRenderer::~HaptRenderer() {
  if (gpu_ && gpu_->context) {
    gpu_->context->makeCurrent();
    auto context = std::move(gpu_->context);
    gpu_.reset();  // GL objects go while their context is current
  }
}

// The pipeline: upload → visible set → order → draw (program, integration tables, the
// draw call) → readback, each a named, timed phase (stages/Phase.h).
ImageRGBA HaptRenderer::render(const Scene& scene, FrameStats& stats) {
  checkScene(scene);
  const TetMesh& mesh = *scene.mesh;
  Gpu& gpu = *gpu_;
  gpu.context->makeCurrent();
  DebugGroup frameGroup("hapt: frame");

  const std::vector<IsoSurface> iso = sortedIsoSurfaces(scene.isoSurfaces);
  const bool normals = !iso.empty() && scene.light.needsNormals();
  const int nodeCount = timePhase(stats, "upload", [&] { return gpu.upload(scene, iso, normals, stats); });

  const glm::dmat4 modelView = scene.camera.viewMatrix() * glm::translate(glm::dmat4(1.0), mesh.origin);
  const glm::dmat4 projection = scene.camera.projectionMatrix(double(scene.width) / double(scene.height));
  const std::vector<float> isoCuts = isoValues(iso);
  const VisibleCells visible = timePhase(stats, "cull", [&] {
    return gpu.visibleSet.update({.mesh = mesh, .array = scene.array, .tf = scene.tf, .isoValues = isoCuts,
                                  .volume = scene.volume, .localToClip = projection * modelView,
                                  .mayLag = scene.interactive},
                                 stats);
  });

  const GLuint order = timePhase(stats, "sort", [&] {
    return gpu.ordering.update(mesh, sortViewFrom(scene.camera), visible, stats);
  });

  const Frame frame{scene, modelView, projection,
                    SceneVariant{nodeCount, int(iso.size()), scene.volume, scene.camera.parallel,
                                 !iso.empty() && !normals},
                    normals, visible.count, order};
  const double projecting =
      timePhase(stats, "draw", [&] { return gpu.draw(config_, frame, stats); }, PhaseEnd::Finish);
  if (config_.projection != HaptProjection::Gs) {
    // The projection ran inside the draw phase, chunk by chunk between the draws: its own
    // phase, so that "draw" is the drawing alone and the total stays the frame's.
    for (auto& [name, seconds] : stats.phases)
      if (name == "draw") seconds -= projecting;
    stats.addPhase("project", projecting);
  }

  // A brick's frame (Scene::region) reads only the pixels its box covers.
  ImageRGBA image = timePhase(stats, "readback", [&] {
    return gpu.framebuffer->readback(scene.region.value_or(PixelRect::whole(scene.width, scene.height)));
  });
  stats.setCounter(counter::kTets, double(mesh.cellCount()));
  stats.setCounter(counter::kGpuBytes, double(gpu.bytes()));
  return image;
}

}  // namespace ptvr
