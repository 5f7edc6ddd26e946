#include "gi/LightInjection.h"

#include "gl/Dispatch.h"
#include "gl/GlError.h"
#include "shared/bindings.h"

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
    const glm::uvec3 g = octree.bricks().grid;
    glUniform3ui(program.uniform("brickGrid"), g.x, g.y, g.z);
    glUniform3f(program.uniform("gridOrigin"), octree.grid().origin.x, octree.grid().origin.y,
                octree.grid().origin.z);
    glUniform1f(program.uniform("gridScale"), octree.grid().scale());
    glBindBufferBase(GL_UNIFORM_BUFFER, SVO_BIND_LIGHT_PARAMS, params_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POOL, octree.nodePool().id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_INJECTION, radiance.injection.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_VOXEL_MAP, octree.bricks().voxelMap.id());
    const GLboolean layered = view.faces == 6 ? GL_TRUE : GL_FALSE;
    glBindImageTexture(SVO_IMG_LIGHT_POSITION, view.position.id(), 0, layered, 0, GL_READ_ONLY,
                       GL_RGBA32F);
    glBindImageTexture(SVO_IMG_LIGHT_NORMAL, view.normal.id(), 0, layered, 0, GL_READ_ONLY,
                       GL_RGBA16F);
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
    glUniform3f(resolve.uniform("gridOrigin"), octree.grid().origin.x, octree.grid().origin.y,
                octree.grid().origin.z);
    glUniform1f(resolve.uniform("leafSize"), octree.grid().voxelSize());
    glUniform1i(resolve.uniform("gather"), 1);
    glBindBufferBase(GL_UNIFORM_BUFFER, SVO_BIND_LIGHT_PARAMS, params_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POOL, octree.nodePool().id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POSITIONS,
                     octree.nodePositions().id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_INJECTION, radiance.injection.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_LEAF_VALUES,
                     octree.bricks().leafValues.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_VOXEL_MAP, octree.bricks().voxelMap.id());
    glBindTextureUnit(SVO_TEX_SHADOW_MAP, view.depth ? view.depth.id() : 0);
    dispatchLevelNodes(octree, octree.depth(), resolve);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    glBindTextureUnit(SVO_TEX_SHADOW_MAP, 0);
  }
  gl::checkErrors("inject");
  return stats;
}

}  // namespace svo
