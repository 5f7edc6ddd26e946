#include "gi/LightInjection.h"

#include "gl/Dispatch.h"
#include "gl/GlError.h"

namespace svo {

LightInjection::LightInjection(const gl::ShaderLibrary& shaders)
    : flat_(shaders.build("inject", {"light_injection.comp"})),
      cube_(shaders.build("inject.cube", {"light_injection.comp"}, {{"SVO_CUBE", "1"}})),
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
  }
  gl::checkErrors("inject");
  return stats;
}

}  // namespace svo
