#include "render/CompositePass.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "shared/bindings.h"
#include "shared/dispatch.h"

#include "gl/GlError.h"

namespace svo {
namespace {

gl::Texture constantTexture(const char* label, float value) {
  gl::Texture t(label, GL_TEXTURE_2D);
  glTextureStorage2D(t.id(), 1, GL_RGBA16F, 1, 1);
  const float texel[4] = {value, value, value, 1.0f};
  glTextureSubImage2D(t.id(), 0, 0, 0, 1, 1, GL_RGBA, GL_FLOAT, texel);
  return t;
}

}  // namespace

CompositePass::CompositePass(const gl::ShaderLibrary& shaders)
    : program_(shaders.build("composite", {"render/composite.comp"})),
      bilinear_("composite.bilinear"),
      black_(constantTexture("composite.black", 0.0f)),
      white_(constantTexture("composite.white", 1.0f)) {
  glSamplerParameteri(bilinear_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glSamplerParameteri(bilinear_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glSamplerParameteri(bilinear_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(bilinear_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

void CompositePass::run(const CompositeInputs& in, const CompositeSettings& s,
                        const gl::Texture& linear, const gl::Texture& display, int width,
                        int height, Profiler& profiler) {
  auto scope = profiler.scope("composite");
  for (const auto& [texture, name] :
       {std::pair{in.direct, "direct"}, std::pair{in.emission, "emission"},
        std::pair{in.albedo, "albedo"}}) {
    if (texture == nullptr || !*texture) {
      throw std::invalid_argument(std::string("composite: no ") + name + " texture");
    }
  }
  glBindTextureUnit(SVO_TEX_COMPOSITE_DIRECT, in.direct->id());
  glBindTextureUnit(SVO_TEX_COMPOSITE_EMISSION, in.emission->id());
  glBindTextureUnit(SVO_TEX_COMPOSITE_ALBEDO, in.albedo->id());
  const bool edgeAware = s.edgeAwareUpsample && in.position != nullptr && *in.position &&
                         in.normal != nullptr && *in.normal;
  glBindTextureUnit(SVO_TEX_COMPOSITE_POSITION, edgeAware ? in.position->id() : black_.id());
  glBindTextureUnit(SVO_TEX_COMPOSITE_NORMAL, edgeAware ? in.normal->id() : black_.id());
  glBindTextureUnit(SVO_TEX_COMPOSITE_DIFFUSE,
                    (in.indirect.diffuse != nullptr ? *in.indirect.diffuse : black_).id());
  glBindTextureUnit(SVO_TEX_COMPOSITE_GLOSSY,
                    (in.indirect.glossy != nullptr ? *in.indirect.glossy : black_).id());
  glBindTextureUnit(SVO_TEX_COMPOSITE_AO,
                    (in.indirect.ao != nullptr ? *in.indirect.ao : white_).id());
  for (GLuint unit = SVO_TEX_COMPOSITE_DIFFUSE; unit <= SVO_TEX_COMPOSITE_AO; ++unit)
    glBindSampler(unit, bilinear_.id());
  glBindImageTexture(SVO_IMG_COMPOSITE_LINEAR, linear.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                     GL_RGBA32F);
  glBindImageTexture(SVO_IMG_COMPOSITE_DISPLAY, display.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                     GL_RGBA8);
  program_.use();
  glProgramUniform4f(program_.id(), 0, s.direct, s.indirectDiffuse, s.glossy, s.ao);
  glProgramUniform1f(program_.id(), 1, std::exp2(s.exposureEv));
  glProgramUniform1i(program_.id(), 2, int(s.toneMap));
  glProgramUniform1i(program_.id(), 3, edgeAware ? 1 : 0);
  glDispatchCompute(shared::svoTiles(GLuint(width), SVO_IMAGE_TILE), shared::svoTiles(GLuint(height), SVO_IMAGE_TILE), 1);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                  GL_TEXTURE_UPDATE_BARRIER_BIT);
  for (GLuint unit = SVO_TEX_COMPOSITE_DIFFUSE; unit <= SVO_TEX_COMPOSITE_AO; ++unit)
    glBindSampler(unit, 0);
  gl::checkErrors("composite");
}

}  // namespace svo
