#include "gi/DenseRadiance.h"

#include <string>

#include "dense/DenseBuilder.h"
#include "gl/Dispatch.h"
#include "gl/GlError.h"
#include "shared/bindings.h"

namespace svo {

DenseRadiance::DenseRadiance(const gl::ShaderLibrary& shaders)
    : flat_(shaders.build("dense.inject", {"light_injection.comp"}, {{"SVO_DENSE_STORE", "1"}})),
      cube_(shaders.build("dense.inject.cube", {"light_injection.comp"},
                          {{"SVO_DENSE_STORE", "1"}, {"SVO_CUBE", "1"}})),
      leaves_(shaders.build("dense.radiance", {"dense_radiance.comp"})),
      mipmap_(shaders.build("dense.mipmap", {"dense_mipmap.comp"})),
      resolve_{shaders.build("dense.inject.resolve.point", {"light_injection_resolve.comp"},
                             {{"SVO_DENSE_STORE", "1"}, {"SVO_LIGHT_TYPE", "0"}}),
               shaders.build("dense.inject.resolve.spot", {"light_injection_resolve.comp"},
                             {{"SVO_DENSE_STORE", "1"}, {"SVO_LIGHT_TYPE", "1"}}),
               shaders.build("dense.inject.resolve.directional", {"light_injection_resolve.comp"},
                             {{"SVO_DENSE_STORE", "1"}, {"SVO_LIGHT_TYPE", "2"}})},
      params_("dense.inject.params", sizeof(shared::LightParams)) {}

InjectionStats DenseRadiance::inject(DenseStore& s, const std::vector<LightView>& views,
                                     const ShadowSettings& shadows, Profiler& profiler) {
  InjectionStats stats;
  auto scope = profiler.scope("inject");
  s.injection.clearToZero();
  for (const LightView& view : views) {
    if (!view.position || !view.normal) continue;
    const shared::LightParams p = view.params(shadows);
    params_.upload(&p, sizeof p);
    const gl::Program& program = view.faces == 6 ? cube_ : flat_;
    program.use();
    const auto texels =
        std::uint64_t(view.resolution) * std::uint64_t(view.resolution) * std::uint64_t(view.faces);
    glUniform1ui(program.uniform("resolution"), GLuint(view.resolution));
    glUniform1ui(program.uniform("faces"), GLuint(view.faces));
    glUniform1ui(program.uniform("depth"), GLuint(s.depth()));
    glUniform1ui(program.uniform("slotCount"), s.voxelCount);
    glUniform3f(program.uniform("gridOrigin"), s.grid.origin.x, s.grid.origin.y, s.grid.origin.z);
    glUniform1f(program.uniform("gridScale"), s.grid.scale());
    glBindBufferBase(GL_UNIFORM_BUFFER, SVO_BIND_LIGHT_PARAMS, params_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_INJECTION, s.injection.id());
    const GLboolean layered = view.faces == 6 ? GL_TRUE : GL_FALSE;
    glBindImageTexture(SVO_IMG_LIGHT_POSITION, view.position.id(), 0, layered, 0, GL_READ_ONLY,
                       GL_RGBA32F);
    glBindImageTexture(SVO_IMG_LIGHT_NORMAL, view.normal.id(), 0, layered, 0, GL_READ_ONLY,
                       GL_RGBA16F);
    glBindImageTexture(SVO_IMG_LIGHT_DENSE_INDEX, s.index.id(), 0, GL_TRUE, 0, GL_READ_ONLY,
                       GL_R32UI);
    gl::dispatchThreads(texels);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    stats.texels += texels;

    // This light's mean per voxel, or its value at voxels no texel reached: the octree's
    // resolve (LightInjection::run), per slot.
    if (s.voxelCount == 0) continue;
    const int type = view.light.type == LightType::Point  ? 0
                     : view.light.type == LightType::Spot ? 1
                                                          : 2;
    const gl::Program& resolve = resolve_[type];
    resolve.use();
    bindDenseSlots(resolve, s);
    glUniform3f(resolve.uniform("gridOrigin"), s.grid.origin.x, s.grid.origin.y, s.grid.origin.z);
    glUniform1f(resolve.uniform("leafSize"), s.grid.voxelSize());
    glUniform1i(resolve.uniform("gather"), 1);
    glBindBufferBase(GL_UNIFORM_BUFFER, SVO_BIND_LIGHT_PARAMS, params_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_INJECTION, s.injection.id());
    glBindTextureUnit(SVO_TEX_VOXEL_NORMAL, s.normal.id());
    glBindTextureUnit(SVO_TEX_SHADOW_MAP, view.depth ? view.depth.id() : 0);
    gl::dispatchThreads(s.voxelCount);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    glBindTextureUnit(SVO_TEX_SHADOW_MAP, 0);
  }
  gl::checkErrors("dense.inject");
  return stats;
}

void DenseRadiance::run(DenseStore& s, Profiler& profiler) const {
  auto scope = profiler.scope("radiance");
  {
    auto leaves = profiler.scope("radiance.leaves");
    if (s.radianceStale) {
      // Voxels the geometry no longer holds must read 0; the pass below writes only the
      // occupied ones.
      const float zero[4] = {0, 0, 0, 0};
      for (const gl::Texture& t : s.radiance) glClearTexImage(t.id(), 0, GL_RGBA, GL_FLOAT, zero);
      s.radianceStale = false;
    }
    if (s.voxelCount > 0) {
      leaves_.use();
      bindDenseSlots(leaves_, s);
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_INJECTION, s.injection.id());
      glBindTextureUnit(SVO_TEX_VOXEL_ALBEDO, s.albedo.id());
      glBindTextureUnit(SVO_TEX_VOXEL_EMISSION, s.emission.id());
      for (GLuint d = 0; d < 6; ++d) {
        glBindImageTexture(SVO_IMG_RADIANCE_XP + d, s.radiance[d].id(), 0, GL_TRUE, 0,
                           GL_WRITE_ONLY, GL_RGBA16F);
      }
      gl::dispatchThreads(s.voxelCount);
      glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
    }
  }
  mipmap_.use();
  for (GLuint d = 0; d < 6; ++d) glBindTextureUnit(SVO_TEX_RADIANCE_XP + d, s.radiance[d].id());
  for (int level = 1; level <= s.depth(); ++level) {
    auto m = profiler.scope("radiance.mipmap.level" + std::to_string(s.depth() - level));
    const int n = s.resolution() >> level;
    glUniform1i(mipmap_.uniform("level"), level);
    glUniform1i(mipmap_.uniform("size"), n);
    for (GLuint d = 0; d < 6; ++d) {
      glBindImageTexture(SVO_IMG_RADIANCE_XP + d, s.radiance[d].id(), level, GL_TRUE, 0,
                         GL_WRITE_ONLY, GL_RGBA16F);
    }
    const GLuint g = shared::svoTiles(GLuint(n), SVO_VOLUME_TILE);
    glDispatchCompute(g, g, g);
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
  }
  gl::checkErrors("dense.radiance");
}

}  // namespace svo
