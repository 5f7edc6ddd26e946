#include "render/GBufferPass.h"

#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "gl/GlError.h"
#include "shared/bindings.h"

namespace svo {
namespace {

gl::Texture makeTarget(const char* label, GLenum format, int width, int height) {
  gl::Texture t(label, GL_TEXTURE_2D);
  glTextureStorage2D(t.id(), 1, format, width, height);
  glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

}  // namespace

GBuffer makeGBuffer(int width, int height) {
  GBuffer g;
  g.width = width;
  g.height = height;
  g.position = makeTarget("gbuffer.position", GL_RGBA32F, width, height);
  g.normal = makeTarget("gbuffer.normal", GL_RGBA16F, width, height);
  g.albedo = makeTarget("gbuffer.albedo", GL_RGBA16F, width, height);
  g.emission = makeTarget("gbuffer.emission", GL_RGBA16F, width, height);
  g.depth = makeTarget("gbuffer.depth", GL_DEPTH_COMPONENT32F, width, height);
  gl::checkErrors("gbuffer.allocate");
  return g;
}

glm::mat4 cameraView(const Camera& camera) {
  return glm::lookAt(camera.position, camera.target, camera.up);
}

glm::mat4 cameraProjection(const Camera& camera, float aspect) {
  return glm::perspective(glm::radians(camera.fovYDegrees), aspect, camera.nearPlane,
                          camera.farPlane);
}

GBufferPass::GBufferPass(const gl::ShaderLibrary& shaders)
    : program_(shaders.build("gbuffer", {"render/scene.vert", "render/gbuffer.frag"})),
      framebuffer_("gbuffer.framebuffer") {}

void GBufferPass::run(const GpuGeometry& geometry, const Camera& camera, GBuffer& g,
                      Profiler& profiler) {
  auto scope = profiler.scope("gbuffer");
  g.view = cameraView(camera);
  g.projection = cameraProjection(camera, float(g.width) / float(g.height));
  g.cameraPosition = camera.position;

  const GLuint fb = framebuffer_.id();
  glNamedFramebufferTexture(fb, GL_COLOR_ATTACHMENT0, g.position.id(), 0);
  glNamedFramebufferTexture(fb, GL_COLOR_ATTACHMENT1, g.normal.id(), 0);
  glNamedFramebufferTexture(fb, GL_COLOR_ATTACHMENT2, g.albedo.id(), 0);
  glNamedFramebufferTexture(fb, GL_COLOR_ATTACHMENT3, g.emission.id(), 0);
  glNamedFramebufferTexture(fb, GL_DEPTH_ATTACHMENT, g.depth.id(), 0);
  const GLenum buffers[4] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,
                             GL_COLOR_ATTACHMENT3};
  glNamedFramebufferDrawBuffers(fb, 4, buffers);
  if (glCheckNamedFramebufferStatus(fb, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw gl::GlError("gbuffer: the framebuffer is incomplete");
  }
  const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  for (GLint i = 0; i < 4; ++i) glClearNamedFramebufferfv(fb, GL_COLOR, i, zero);
  const float one = 1.0f;
  glClearNamedFramebufferfv(fb, GL_DEPTH, 0, &one);

  glBindFramebuffer(GL_FRAMEBUFFER, fb);
  glViewport(0, 0, g.width, g.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  program_.use();
  const glm::mat4 vp = g.projection * g.view;
  glProgramUniformMatrix4fv(program_.id(), 0, 1, GL_FALSE, &vp[0][0]);
  glProgramUniform3fv(program_.id(), 1, 1, &camera.position[0]);
  glBindVertexArray(geometry.vertexArray().id());
  for (const DrawRange& r : geometry.ranges()) {
    const Material& m = geometry.materials()[r.material];
    glProgramUniform4f(program_.id(), 2, m.albedo.x, m.albedo.y, m.albedo.z, m.specular);
    glProgramUniform4f(program_.id(), 3, m.emission.x, m.emission.y, m.emission.z, m.roughness);
    glBindTextureUnit(SVO_TEX_MATERIAL_ALBEDO, geometry.albedoTexture(r.material).id());
    glDrawArrays(GL_TRIANGLES, GLint(r.firstVertex), GLsizei(r.vertexCount));
  }
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl::checkErrors("gbuffer");
}

}  // namespace svo
