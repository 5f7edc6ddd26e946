#include "octree/BrickWriter.h"

#include "gl/GlError.h"
#include "shared/brick.h"

namespace svo {

BrickWriter::BrickWriter(const gl::ShaderLibrary& shaders)
    : program_(shaders.build("brick.write", {"brick_writer_accumulate.comp"})) {}

void BrickWriter::run(Octree& octree, const FragmentList& list, Profiler& profiler) {
  const BrickPool& pool = octree.bricks;
  octree.leafAccumulators = gl::Buffer(
      "bricks.accumulators", std::size_t(pool.capacity()) * SVO_ACCUMULATOR_WORDS * sizeof(int));
  octree.leafAccumulators.clearToZero();
  {
    auto scope = profiler.scope("brick.write");
    program_.use();
    glUniform1ui(program_.uniform("fragmentCount"), list.count);
    glUniform1ui(program_.uniform("depth"), GLuint(octree.depth()));
    glUniform1ui(program_.uniform("nodeCount"), GLuint(octree.nodeCount()));
    glUniform3ui(program_.uniform("brickGrid"), pool.grid.x, pool.grid.y, pool.grid.z);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, list.buffer.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, octree.nodePool.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, octree.leafAccumulators.id());
    if (list.count > 0) glDispatchCompute((list.count + 63) / 64, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  }
  gl::checkErrors("brick.write");
}

}  // namespace svo
