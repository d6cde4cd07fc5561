#pragma once
// The GL compute backend of the raycast walk (`--renderer raycast --device gpu`, issue
// #16): the walk of raycast/RayWalk.h run by shaders/raycast_walk.comp, one invocation
// per pixel. What it shares with the CPU backend: the walk mesh, the cull's visible
// bytes, the rays (RayWalk::toWalk, Scene::front) and the boundary entries, found on the
// CPU by Embree for each ray (the same list the CPU walk starts from, so both backends
// enter and re-enter alike; Embree is < 1% of a CPU frame). What it shares with hapt: the
// transfer function and iso-surface blocks (stages/SceneUniforms), partial
// pre-integration and the piece loop (hapt_transfer.glsl, hapt_psi.glsl), iso shading
// (iso_shade.glsl). The image is walked in chunks of at most kChunkPixels, so per-pixel
// buffers stay small whatever the image size; the mesh's buffers must fit the context's
// limits (an Error naming the buffer, its size and the limit otherwise).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/Image.h"
#include "raycast/RayWalk.h"
#include "render/FrameStats.h"
#include "render/Scene.h"

namespace ptvr::raycast {

class GlWalk {
public:
  // Creates a headless context on `backend` ("egl", "osmesa").
  GlWalk(const std::string& backend, bool debug);
  ~GlWalk();
  GlWalk(const GlWalk&) = delete;
  GlWalk& operator=(const GlWalk&) = delete;

  // "GL_VENDOR / GL_RENDERER / GL_VERSION" of the context.
  std::string description() const;

  // Pixel (x, y)'s ray (thread-safe; called per chunk on `threads` OpenMP threads).
  using RayAt = std::function<WalkRay(int x, int y)>;
  // Walks one ray per pixel of `region` into `image`. The mesh is uploaded when
  // `meshVersion` changes, the visible bytes when `cullVersion` does. `gradients`: per
  // vertex, empty unless lit surfaces need them.
  void trace(const RayWalk& walk, const Scene& scene, const std::vector<glm::vec3>& gradients,
             std::uint64_t meshVersion, std::uint64_t cullVersion, const RayAt& rayAt, int threads,
             const PixelRect& region, ImageRGBA& image, WalkCounters& counters, FrameStats& stats);

  static constexpr std::size_t kChunkPixels = std::size_t(256) * 256;

private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace ptvr::raycast
