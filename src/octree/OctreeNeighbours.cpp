#include "octree/OctreeNeighbours.h"

#include "gl/Dispatch.h"
#include "gl/GlError.h"

namespace svo {

OctreeNeighbours::OctreeNeighbours(const gl::ShaderLibrary& shaders)
    : program_(shaders.build("octree.neighbours", {"octree_neighbours.comp"})) {}

void OctreeNeighbours::run(Octree& octree, Profiler& profiler) {
  const int D = octree.depth();
  octree.neighbourPool =
      gl::Buffer("octree.neighbours", octree.nodeCount() * 6 * sizeof(std::uint32_t));
  {
    auto scope = profiler.scope("octree.neighbours");
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, octree.nodePool.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, octree.neighbourPool.id());
    program_.use();
    for (int l = 1; l <= D; ++l) {
      const GLuint parentNodes = l == 1 ? 1u : octree.levelTiles[std::size_t(l - 1)] * 8u;
      if (parentNodes == 0) break;
      glUniform1ui(program_.uniform("level"), GLuint(l));
      glUniform1ui(program_.uniform("parentStart"),
                   l == 1 ? 0u : octree.levelStart[std::size_t(l - 1)]);
      glUniform1ui(program_.uniform("parentNodes"), parentNodes);
      gl::dispatchThreads(parentNodes);
      glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }
  }
  gl::checkErrors("octree.neighbours");
}

}  // namespace svo
