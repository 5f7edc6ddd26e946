#include "gi/LightInjection.h"

#include "gl/Dispatch.h"
#include "gl/GlError.h"

namespace svo {

LightInjection::LightInjection(const gl::ShaderLibrary& shaders)
    : flat_(shaders.build("inject", {"light_injection.comp"})),
      cube_(shaders.build("inject.cube", {"light_injection.comp"}, {{"SVO_CUBE", "1"}})),
      resolve_{shaders.build("inject.resolve.point", {"light_injection_resolve.comp"},
                             {{"SVO_LIGHT_TYPE", "0"}}),
               shaders.build("inject.resolve.spot", {"light_injection_resolve.comp"},
                             {{"SVO_LIGHT_TYPE", "1"}}),
               shaders.build("inject.resolve.directional", {"light_injection_resolve.comp"},
                             {{"SVO_LIGHT_TYPE", "2"}})},
      params_("inject.params", sizeof(shared::LightParams)) {}

InjectionStats LightInjection::run(const Octree& octree, RadiancePool& radiance,
                                   const std::vector<LightView>& views,
                                   const ShadowSettings& shadows, Profiler& profiler) {
  InjectionStats stats;
  auto scope = profiler.scope("inject");
  radiance.injection.clearToZero();
  for (const LightView& view : views) {
    if (!view.position || !view.normal) continue;
    const shared::LightParams p = view.params(shadows);
    params_.upload(&p, sizeof p);
    const gl::Program& program = view.faces == 6 ? cube_ : flat_;
    program.use();
    const auto texels = std::uint64_t(view.resolution) * std::uint64_t(view.resolution) *
                        std::uint64_t(view.faces);
    glUniform1ui(program.uniform("resolution"), GLuint(view.resolution));
    glUniform1ui(program.uniform("faces"), GLuint(view.faces));
    glUniform1ui(program.uniform("depth"), GLuint(octree.depth()));
    glUniform1ui(program.uniform("nodeCount"), GLuint(octree.nodeCount()));
    const glm::uvec3 g = octree.bricks.grid;
    glUniform3ui(program.uniform("brickGrid"), g.x, g.y, g.z);
    glUniform3f(program.uniform("gridOrigin"), octree.grid.origin.x, octree.grid.origin.y,
                octree.grid.origin.z);
    glUniform1f(program.uniform("gridScale"), octree.grid.scale());
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, params_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, octree.nodePool.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 16, radiance.injection.id());
    const GLboolean layered = view.faces == 6 ? GL_TRUE : GL_FALSE;
    glBindImageTexture(0, view.position.id(), 0, layered, 0, GL_READ_ONLY, GL_RGBA32F);
    glBindImageTexture(1, view.normal.id(), 0, layered, 0, GL_READ_ONLY, GL_RGBA16F);
    gl::dispatchThreads(texels);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    stats.texels += texels;

    // This light's mean per leaf, or its value at leaves no texel reached.
    const int type = view.light.type == LightType::Point         ? 0
                     : view.light.type == LightType::Spot        ? 1
                                                                 : 2;
    const gl::Program& resolve = resolve_[type];
    resolve.use();
    glUniform3ui(resolve.uniform("brickGrid"), g.x, g.y, g.z);
    glUniform3f(resolve.uniform("gridOrigin"), octree.grid.origin.x, octree.grid.origin.y,
                octree.grid.origin.z);
    glUniform1f(resolve.uniform("leafSize"), octree.grid.voxelSize());
    glUniform1i(resolve.uniform("gather"), 1);
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, params_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, octree.nodePool.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 8, octree.nodePositions.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 16, radiance.injection.id());
    glBindTextureUnit(1, octree.bricks.textures.normal.id());
    glBindTextureUnit(3, view.depth ? view.depth.id() : 0);
    dispatchLevelNodes(octree, octree.depth(), resolve);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    glBindTextureUnit(3, 0);
  }
  gl::checkErrors("inject");
  return stats;
}

}  // namespace svo
