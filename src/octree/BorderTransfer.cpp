#include "octree/BorderTransfer.h"

#include "gl/GlError.h"

namespace svo {

BorderTransfer::BorderTransfer(const gl::ShaderLibrary& shaders)
    : program_(shaders.build("border.transfer", {"border_transfer.comp"})) {}

void BorderTransfer::run(Octree& octree, Profiler& profiler) {
  const int D = octree.depth();
  const BrickPool& pool = octree.bricks;
  const GLuint leafNodes = octree.levelTiles[std::size_t(D)] * 8u;
  {
    auto scope = profiler.scope("border.transfer");
    program_.use();
    glUniform1ui(program_.uniform("leafStart"), octree.levelStart[std::size_t(D)]);
    glUniform1ui(program_.uniform("leafNodes"), leafNodes);
    glUniform1ui(program_.uniform("depth"), GLuint(D));
    glUniform1ui(program_.uniform("nodeCount"), GLuint(octree.nodeCount()));
    glUniform3ui(program_.uniform("brickGrid"), pool.grid.x, pool.grid.y, pool.grid.z);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, octree.nodePool.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, octree.neighbourPool.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, octree.leafAccumulators.id());
    glBindImageTexture(0, pool.albedo.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA8);
    glBindImageTexture(1, pool.normal.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA8);
    glBindImageTexture(2, pool.emission.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    if (leafNodes > 0) glDispatchCompute((leafNodes + 63) / 64, 1, 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT |
                    GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  }
  gl::checkErrors("border.transfer");
}

}  // namespace svo
