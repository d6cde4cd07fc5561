#pragma once
// The HAPT draw: what the stages produced, bound where shaders/hapt.vert,
// hapt_exact.geom / hapt_fan.geom and hapt.frag read it, and the one draw call, one point
// per visible cell in back-to-front order, blended with premultiplied `over`.
#include <cstddef>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "gl/Handles.h"
#include "gl/Program.h"
#include "render/Scene.h"
#include "stages/MeshUpload.h"

namespace ptvr {

// The eye-space ray xy per pixel (uRayScale): hapt.frag's ray, and the silhouettes' growth.
glm::vec2 pixelRayScale(const Scene& scene, const glm::dmat4& projection);

// uModelView (camera-relative: mesh-local offsets straight to eye space), uProjection,
// uNear, uFar and the pixel's eye-space ray (uRayScale, uRayOffset).
void setCameraUniforms(const Program& program, const Scene& scene, const glm::dmat4& modelView,
                       const glm::dmat4& projection);

// The iso-surfaces' material and light (eye space; w = 0 for the headlight).
void setIsoUniforms(const Program& program, const Scene& scene);

// HaptConfig::textureBuffers: the mesh's positions, current scalars and cells seen as
// texture buffers on their units (the same buffers; a profiling variant).
class TexelViews {
public:
  void bind(const MeshUpload& mesh);

private:
  GLTexture positions_, scalars_, cells_;
};

// Back-to-front premultiplied `over` blending (no depth test, no culling) while it lives.
struct OverBlending {
  OverBlending();
  ~OverBlending();
  OverBlending(const OverBlending&) = delete;
  OverBlending& operator=(const OverBlending&) = delete;
};

// The draw call: `count` points from the bound order, blended back to front.
void drawCells(const GLVertexArray& vao, std::size_t count);

}  // namespace ptvr
