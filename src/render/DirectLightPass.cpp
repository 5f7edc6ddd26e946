#include "render/DirectLightPass.h"

#include "gl/GlError.h"
#include "shared/bindings.h"
#include "shared/dispatch.h"

namespace svo {
namespace {

void dispatchPixels(int width, int height) {
  glDispatchCompute(shared::svoTiles(GLuint(width), SVO_IMAGE_TILE), shared::svoTiles(GLuint(height), SVO_IMAGE_TILE), 1);
}

}  // namespace

DirectLightPass::DirectLightPass(const gl::ShaderLibrary& shaders)
    : init_(shaders.build("direct_light_init", {"render/direct_light_init.comp"})),
      params_("direct_light.params", sizeof(shared::LightParams)) {
  const char* names[3] = {"direct_light.point", "direct_light.spot", "direct_light.directional"};
  for (int t = 0; t < 3; ++t) {
    perType_[t] = shaders.build(names[t], {"render/direct_light.comp"},
                                {{"SVO_LIGHT_TYPE", std::to_string(t)}});
  }
}

void DirectLightPass::run(const GBuffer& g, const std::vector<LightView>& lights,
                          const RenderSettings& settings, const gl::Texture& target,
                          Profiler& profiler, const gl::Texture* coneVisibility) {
  auto scope = profiler.scope("direct");
  glBindTextureUnit(SVO_TEX_G_POSITION, g.position.id());
  glBindTextureUnit(SVO_TEX_G_NORMAL, g.normal.id());
  glBindTextureUnit(SVO_TEX_G_ALBEDO, g.albedo.id());
  glBindImageTexture(SVO_IMG_DIRECT, target.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA32F);

  init_.use();
  const glm::vec3 ambient = settings.ambient ? settings.ambientRadiance : glm::vec3(0.0f);
  glProgramUniform3fv(init_.id(), 0, 1, &ambient[0]);
  dispatchPixels(g.width, g.height);

  const GLuint visibility = coneVisibility != nullptr ? coneVisibility->id() : 0;
  glBindTextureUnit(SVO_TEX_CONE_VISIBILITY, visibility);
  int index = 0;
  for (const LightView& view : lights) {
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    const shared::LightParams p = view.params(settings.shadows);
    params_.upload(&p, sizeof p);
    const gl::Program& program = perType_[p.type];
    program.use();
    glProgramUniform3fv(program.id(), 0, 1, &g.cameraPosition[0]);
    glProgramUniform1i(program.id(), 1, visibility != 0 && index < 4 ? index : -1);
    ++index;
    glBindBufferBase(GL_UNIFORM_BUFFER, SVO_BIND_LIGHT_PARAMS, params_.id());
    // A view without maps (shadows off) is not looked up: p.shadows is 0.
    glBindTextureUnit(SVO_TEX_SHADOW_MAP, view.depth ? view.depth.id() : 0);
    dispatchPixels(g.width, g.height);
  }
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                  GL_TEXTURE_UPDATE_BARRIER_BIT);
  glBindTextureUnit(SVO_TEX_SHADOW_MAP, 0);
  gl::checkErrors("direct");
}

}  // namespace svo
