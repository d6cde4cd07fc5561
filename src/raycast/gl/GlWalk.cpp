#include "raycast/gl/GlWalk.h"

#include <algorithm>
#include <cstring>
#include <string>

#include <omp.h>

#include "core/Clock.h"
#include "core/Error.h"
#include "gl/Bindings.h"
#include "gl/BufferLimits.h"
#include "gl/Context.h"
#include "gl/Debug.h"
#include "gl/GL.h"
#include "gl/Handles.h"
#include "stages/GpuBuffer.h"
#include "stages/ProgramCache.h"
#include "stages/SceneUniforms.h"

namespace ptvr::raycast {

namespace {

constexpr int kLocal = 8;  // raycast_walk.comp's local size, both axes
constexpr int kCounters = 10;  // RAYCAST_COUNTERS

// A chunk's per-pixel data as the shader reads it.
struct GpuRay {
  glm::vec4 oNear, dFar, extra;
};

}  // namespace

struct GlWalk::State {
  std::unique_ptr<Context> context;
  BufferLimits limits;
  GLint maxGroups[2] = {0, 0};
  SceneUniforms uniforms{{"raycast", "raycast"}};
  ProgramCache programs;
  GLBuffer vertices, cells, boundary, visible, gradients;
  std::uint64_t meshVersion = ~std::uint64_t(0), cullVersion = ~std::uint64_t(0);
  std::size_t gradientCount = 0;

  // The walk mesh, the visible bytes and the gradients, each when it changed (`where`
  // names the mesh in the size errors).
  void upload(const RayWalk& walk, const std::vector<glm::vec3>& gradientValues, std::uint64_t newMeshVersion,
              std::uint64_t newCullVersion, const std::string& where);
  // The scene's uniform blocks, its program variant and uniforms, and the mesh's buffers
  // bound; returns the program.
  const Program& bind(const RayWalk& walk, const Scene& scene, bool lit, FrameStats& stats);
};

GlWalk::GlWalk(const std::string& backend, bool debug) : state_(std::make_unique<State>()) {
  state_->context = createHeadlessContext(backend, debug);
  state_->limits = queryBufferLimits();
  glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, 0, &state_->maxGroups[0]);
  glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, 1, &state_->maxGroups[1]);
  GLint maxBlocks = 0;
  glGetIntegerv(GL_MAX_COMPUTE_SHADER_STORAGE_BLOCKS, &maxBlocks);
  GLint bindings = 0;
  glGetIntegerv(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS, &bindings);
  if (bindings <= GLint(binding::ssboBoundary))
    throw Error("raycast: --device gpu: this GL context has " + std::to_string(bindings) +
                " shader storage buffer bindings (GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS); the walk binds up to " +
                std::to_string(binding::ssboBoundary) + ": use --device cpu");
  // raycast_walk.comp reads up to 11 storage blocks (vertices, cells, boundary, rays,
  // entry ranges and list, image, counters, visible bytes, gradients).
  if (maxBlocks < 11)
    throw Error("raycast: --device gpu: this GL context allows " + std::to_string(maxBlocks) +
                " shader storage blocks in a compute shader (GL_MAX_COMPUTE_SHADER_STORAGE_BLOCKS); the walk "
                "needs 11: use --device cpu");
}

GlWalk::~GlWalk() {
  if (state_ && state_->context) {
    state_->context->makeCurrent();
    auto context = std::move(state_->context);
    state_.reset();  // GL objects go while their context is current
  }
}

std::string GlWalk::description() const { return state_->context->description(); }

namespace {

// A buffer of `what` must fit one storage block; the advice is raycast's.
void fits(const std::string& what, std::size_t bytes, std::size_t limit) {
  checkBufferFits(what, bytes, limit, "GL_MAX_SHADER_STORAGE_BLOCK_SIZE",
                  "use --device cpu (no buffer limit), or a budget (--gpu-memory, --brick-cells) that draws "
                  "the mesh in bricks that fit");
}

}  // namespace

void GlWalk::State::upload(const RayWalk& walk, const std::vector<glm::vec3>& gradientValues,
                           std::uint64_t newMeshVersion, std::uint64_t newCullVersion, const std::string& where) {
  const WalkMesh& mesh = walk.mesh();
  const std::size_t limit = limits.maxShaderStorageBlockSize;
  if (newMeshVersion != meshVersion) {
    fits(where + ": the walk's vertex buffer (" + std::to_string(mesh.vertices.size()) + " x 16 bytes)",
         bufferBytes(mesh.vertices.size(), 16), limit);
    fits(where + ": the walk's cell buffer (" + std::to_string(mesh.cells.size()) + " x 32 bytes)",
         bufferBytes(mesh.cells.size(), 32), limit);
    fits(where + ": the boundary buffer (" + std::to_string(mesh.boundary.size()) + " x 16 bytes)",
         bufferBytes(mesh.boundary.size(), 16), limit);
    std::vector<glm::uvec4> tris(mesh.boundary.size());
    for (std::size_t i = 0; i < tris.size(); ++i) {
      const auto& b = mesh.boundary[i];
      tris[i] = {b.v[0], b.v[1], b.v[2], (std::uint32_t(b.cell) << 2) | std::uint32_t(b.face)};
    }
    vertices = makeDynamicBuffer(mesh.vertices.data(), mesh.vertices.size() * 16, "raycast vertices");
    cells = makeDynamicBuffer(mesh.cells.data(), mesh.cells.size() * 32, "raycast cells");
    boundary = makeDynamicBuffer(tris.data(), tris.size() * 16, "raycast boundary");
    meshVersion = newMeshVersion;
    gradientCount = 0;
  }
  if (newCullVersion != cullVersion) {
    const std::vector<std::uint8_t>& bytes = walk.visible();
    std::vector<std::uint8_t> padded(bytes.size() + 4 - bytes.size() % 4, 0);
    std::copy(bytes.begin(), bytes.end(), padded.begin());
    fits(where + ": the visible-cell buffer (" + std::to_string(bytes.size()) + " bytes)", padded.size(), limit);
    visible = makeDynamicBuffer(padded.data(), padded.size(), "raycast visible cells");
    cullVersion = newCullVersion;
  }
  if (!gradientValues.empty() && gradientCount != gradientValues.size()) {
    fits(where + ": the gradient buffer (" + std::to_string(gradientValues.size()) + " x 16 bytes)",
         bufferBytes(gradientValues.size(), 16), limit);
    std::vector<glm::vec4> g(gradientValues.size());
    for (std::size_t i = 0; i < g.size(); ++i) g[i] = glm::vec4(gradientValues[i], 0.f);
    gradients = makeDynamicBuffer(g.data(), g.size() * 16, "raycast gradients");
    gradientCount = gradientValues.size();
  }
}

const Program& GlWalk::State::bind(const RayWalk& walk, const Scene& scene, bool lit, FrameStats& stats) {
  // The variant: the transfer function's and the surfaces' counts, as hapt's.
  const int nodes = uniforms.uploadTransferFunction(scene.tf, limits);
  const std::vector<IsoSurface> sorted = sortedIsoSurfaces(scene.isoSurfaces);
  uniforms.uploadIsoSurfaces(sorted, limits, stats);
  const bool volume = scene.volume && !scene.tf.nodes().empty();
  std::vector<std::string> defines = {"HAPT_NODE_COUNT " + std::to_string(nodes)};
  if (!sorted.empty()) defines.push_back("HAPT_ISO_COUNT " + std::to_string(sorted.size()));
  if (!sorted.empty() && !lit) defines.push_back("HAPT_ISO_UNLIT");
  if (!volume) defines.push_back("RAYCAST_NO_VOLUME");
  std::string variant;
  for (const auto& d : defines) variant += d + ";";
  const Program& program =
      programs.get(variant, [&] { return ProgramDesc{.compute = "raycast_walk.comp", .defines = defines}; });
  program.use();
  const GLuint id = program.id();
  glProgramUniform1ui(id, program.uniform("uMaxSteps"), GLuint(std::min<std::size_t>(walk.maxSteps(), 0xffffffffu)));
  glProgramUniform1f(id, program.uniform("uLengthScale"), walk.lengthScale());
  if (!sorted.empty()) {
    const Light& light = scene.light;
    glProgramUniform4f(id, program.uniform("uIsoMaterial"), float(light.ambient), float(light.diffuse),
                       float(light.specular), float(light.shininess));
    const glm::dvec3 lightLocal = light.position - scene.mesh->origin;
    glProgramUniform4f(id, program.uniform("uIsoLight"), float(lightLocal.x), float(lightLocal.y),
                       float(lightLocal.z), light.headlight ? 0.f : 1.f);
    const glm::dvec3& centre = walk.mesh().centre;
    glProgramUniform4f(id, program.uniform("uCentre"), float(centre.x), float(centre.y), float(centre.z), 0.f);
  }
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboPositions, vertices.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboTets, cells.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboBoundary, boundary.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboVisible, visible.id());
  if (lit) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboGradients, gradients.id());
  glBindBufferBase(GL_UNIFORM_BUFFER, binding::uboParams, uniforms.transferFunction().id());
  if (!sorted.empty()) glBindBufferBase(GL_UNIFORM_BUFFER, binding::uboIso, uniforms.isoSurfaces().id());
  return program;
}

void GlWalk::trace(const RayWalk& walk, const Scene& scene, const std::vector<glm::vec3>& gradients,
                   std::uint64_t meshVersion, std::uint64_t cullVersion, const RayAt& rayAt, int threads,
                   const PixelRect& region, ImageRGBA& image, WalkCounters& counters, FrameStats& stats) {
  State& s = *state_;
  s.context->makeCurrent();
  const std::string where = "raycast: --device gpu: " +
                            (scene.mesh->sourcePath.empty() ? std::string("<memory>") : scene.mesh->sourcePath);
  s.upload(walk, gradients, meshVersion, cullVersion, where);
  const Program& program = s.bind(walk, scene, !gradients.empty(), stats);
  const GLuint id = program.id();

  // Chunks of whole rows of the region (at most kChunkPixels; at least one row).
  const int w = region.x1 - region.x0, h = region.y1 - region.y0;
  const int rowsPerChunk = std::max(1, int(kChunkPixels / std::size_t(std::max(w, 1))));
  const int groupsX = (w + kLocal - 1) / kLocal;
  if (groupsX > s.maxGroups[0])
    throw Error("raycast: --device gpu: an image " + std::to_string(w) + " pixels wide needs " +
                std::to_string(groupsX) + " work groups across, over GL_MAX_COMPUTE_WORK_GROUP_COUNT[0] = " +
                std::to_string(s.maxGroups[0]) + ": use --device cpu or a narrower --size");
  double entrySeconds = 0, walkSeconds = 0;
  std::vector<std::vector<Entry>> hits;
  std::vector<GpuRay> chunkRays;
  std::vector<glm::uvec2> ranges;
  std::vector<glm::uvec2> list;
  std::vector<glm::vec4> colours;
  for (int row = 0; row < h; row += rowsPerChunk) {
    const int rows = std::min(rowsPerChunk, h - row);
    const std::size_t n = std::size_t(w) * std::size_t(rows), first = std::size_t(row) * std::size_t(w);
    // Entries on the CPU: Embree, as the CPU walk finds them.
    auto t0 = Clock::now();
    hits.resize(n);
    chunkRays.resize(n);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 256)
    for (std::int64_t i = 0; i < std::int64_t(n); ++i) {
      const WalkRay r = rayAt(region.x0 + int((first + std::size_t(i)) % std::size_t(w)),
                              region.y0 + int((first + std::size_t(i)) / std::size_t(w)));
      chunkRays[std::size_t(i)] = {glm::vec4(r.o, r.tNear), glm::vec4(r.d, r.tFar), glm::vec4(r.stopAlpha, 0, 0, 0)};
      hits[std::size_t(i)].clear();
      if (r.tFar > r.tNear && !walk.drawsNothing()) walk.entries().entering(r.o, r.d, r.tFar, hits[std::size_t(i)]);
    }
    ranges.resize(n);
    list.clear();
    for (std::size_t i = 0; i < n; ++i) {
      ranges[i].x = std::uint32_t(list.size());
      for (const Entry& e : hits[i]) {
        std::uint32_t tBits;
        std::memcpy(&tBits, &e.t, sizeof tBits);
        list.emplace_back(std::uint32_t(e.triangle), tBits);
      }
      ranges[i].y = std::uint32_t(list.size());
    }
    if (list.empty()) list.emplace_back(0u, 0u);
    fits(where + ": a chunk's entry list (" + std::to_string(list.size()) + " x 8 bytes)",
         bufferBytes(list.size(), 8), s.limits.maxShaderStorageBlockSize);
    entrySeconds += secondsSince(t0);

    t0 = Clock::now();
    DebugGroup group("raycast: walk (gpu)");
    GLBuffer rayBuffer = makeDynamicBuffer(chunkRays.data(), n * sizeof(GpuRay), "raycast rays");
    GLBuffer rangeBuffer = makeDynamicBuffer(ranges.data(), n * sizeof(glm::uvec2), "raycast entry ranges");
    GLBuffer listBuffer = makeDynamicBuffer(list.data(), list.size() * sizeof(glm::uvec2), "raycast entries");
    GLBuffer imageBuffer = makeDynamicBuffer(nullptr, n * sizeof(glm::vec4), "raycast image");
    const std::vector<std::uint32_t> zero(2 * kCounters, 0);
    GLBuffer counterBuffer = makeDynamicBuffer(zero.data(), zero.size() * 4, "raycast counters");
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboRays, rayBuffer.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboEntries, rangeBuffer.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboEntryList, listBuffer.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboImage, imageBuffer.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding::ssboCounters, counterBuffer.id());
    glProgramUniform2ui(id, program.uniform("uChunk"), GLuint(w), GLuint(rows));
    glDispatchCompute(GLuint(groupsX), GLuint((rows + kLocal - 1) / kLocal), 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    colours.resize(n);
    glGetNamedBufferSubData(imageBuffer.id(), 0, GLsizeiptr(n * sizeof(glm::vec4)), colours.data());
    std::vector<std::uint32_t> c(2 * kCounters);
    glGetNamedBufferSubData(counterBuffer.id(), 0, GLsizeiptr(c.size() * 4), c.data());
    walkSeconds += secondsSince(t0);
    for (std::size_t i = 0; i < n; ++i) {
      float* p = image.at(region.x0 + int(i % std::size_t(w)), region.y0 + row + int(i / std::size_t(w)));
      for (int k = 0; k < 4; ++k) p[k] = colours[i][k];
    }
    std::uint64_t* fields[kCounters] = {&counters.rays,       &counters.steps,      &counters.transparentSteps,
                                        &counters.entries,    &counters.reentries,  &counters.terminated,
                                        &counters.fallbacks,  &counters.stepLimits, &counters.pieces,
                                        &counters.isoHits};
    for (int k = 0; k < kCounters; ++k)
      *fields[k] += std::uint64_t(c[std::size_t(2 * k)]) | (std::uint64_t(c[std::size_t(2 * k + 1)]) << 32);
  }
  stats.addPhase("rays + entries", entrySeconds);
  stats.addPhase("walk (gpu)", walkSeconds);
}

}  // namespace ptvr::raycast
