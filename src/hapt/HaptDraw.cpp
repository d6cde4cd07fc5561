#include "hapt/HaptDraw.h"

#include <glm/gtc/type_ptr.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "gl/Bindings.h"
#include "gl/Debug.h"

namespace ptvr {

glm::vec2 pixelRayScale(const Scene& scene, const glm::dmat4& projection) {
  // The pixel's ray in eye space, xy = gl_FragCoord.xy·scale + offset (hapt.frag): at
  // depth 1 under perspective, on the camera plane when parallel; both are ndc / diag(P).
  return glm::vec2(2.0 / (double(scene.width) * projection[0][0]),
                   2.0 / (double(scene.height) * projection[1][1]));
}

void setCameraUniforms(const Program& program, const Scene& scene, const glm::dmat4& modelView,
                       const glm::dmat4& projectionD) {
  const Camera& camera = scene.camera;
  // Camera-relative: view × translate(origin) in double, so the float matrix maps the
  // small mesh-local offsets straight to eye space.
  const glm::mat4 mv(modelView);
  const glm::mat4 projection(projectionD);
  const glm::vec2 rayScale = pixelRayScale(scene, projectionD);
  const glm::vec2 rayOffset(-1.0 / projectionD[0][0], -1.0 / projectionD[1][1]);
  glProgramUniformMatrix4fv(program.id(), program.uniform("uModelView"), 1, GL_FALSE,
                            glm::value_ptr(mv));
  glProgramUniformMatrix4fv(program.id(), program.uniform("uProjection"), 1, GL_FALSE,
                            glm::value_ptr(projection));
  glProgramUniform1f(program.id(), program.uniform("uNear"), float(camera.nearClip));
  glProgramUniform1f(program.id(), program.uniform("uFar"), float(camera.farClip));
  glProgramUniform2f(program.id(), program.uniform("uRayScale"), rayScale.x, rayScale.y);
  glProgramUniform2f(program.id(), program.uniform("uRayOffset"), rayOffset.x, rayOffset.y);
}

void setIsoUniforms(const Program& program, const Scene& scene) {
  const Light& light = scene.light;
  glProgramUniform4f(program.id(), program.uniform("uIsoMaterial"), float(light.ambient),
                     float(light.diffuse), float(light.specular), float(light.shininess));
  // A point light goes to eye space in double (world coordinates may be large); the
  // headlight is at the eye (hapt.frag says how, for both projections).
  const glm::dvec4 lightEye = scene.camera.viewMatrix() * glm::dvec4(light.position, 1.0);
  glProgramUniform4f(program.id(), program.uniform("uIsoLight"), float(lightEye.x),
                     float(lightEye.y), float(lightEye.z), light.headlight ? 0.f : 1.f);
}

void TexelViews::bind(const MeshUpload& mesh) {
  auto view = [](GLTexture& tex, GLenum format, const GLBuffer& buffer) {
    if (!tex) tex = GLTexture::create(GL_TEXTURE_BUFFER);
    glTextureBuffer(tex.id(), format, buffer.id());
  };
  view(positions_, GL_RGBA32F, mesh.positions());
  view(scalars_, GL_R32F, mesh.scalars());
  view(cells_, GL_RGBA32UI, mesh.cells());
  glBindTextureUnit(binding::texPositions, positions_.id());
  glBindTextureUnit(binding::texScalars, scalars_.id());
  glBindTextureUnit(binding::texTets, cells_.id());
}

OverBlending::OverBlending() {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied back-to-front `over`
}

OverBlending::~OverBlending() { glDisable(GL_BLEND); }

void drawCells(const GLVertexArray& vao, std::size_t count) {
  OverBlending blending;
  glBindVertexArray(vao.id());
  DebugGroup drawGroup("hapt: project + integrate");
  if (count > 0) glDrawArrays(GL_POINTS, 0, GLsizei(count));
}

}  // namespace ptvr
