#include "octree/OctreeNeighbours.h"

#include "gl/Dispatch.h"
#include "gl/GlError.h"
#include "shared/bindings.h"

namespace svo {

OctreeNeighbours::OctreeNeighbours(const gl::ShaderLibrary& shaders)
    : program_(shaders.build("octree.neighbours", {"octree_neighbours.comp"})) {}

void OctreeNeighbours::run(Octree& octree, Profiler& profiler) {
  const int D = octree.depth();
  octree.edit("the neighbour pass", [&](Octree::Contents& c) {
    c.neighbourPool =
        gl::Buffer("octree.neighbours", octree.nodeCount() * 6 * sizeof(std::uint32_t));
  });
  {
    auto scope = profiler.scope("octree.neighbours");
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POOL, octree.nodePool().id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NEIGHBOUR_POOL,
                     octree.neighbourPool().id());
    program_.use();
    for (int l = 1; l <= D; ++l) {
      glUniform1ui(program_.uniform("level"), GLuint(l));
      if (l == 1) {
        glUniform1ui(program_.uniform("parentStart"), 0u);
        glUniform1ui(program_.uniform("parentNodes"), 1u);
        gl::dispatchThreads(1);
      } else {
        for (const Octree::TileRange& r : octree.levelRanges()[std::size_t(l - 1)]) {
          glUniform1ui(program_.uniform("parentStart"), r.start);
          glUniform1ui(program_.uniform("parentNodes"), r.count * 8u);
          gl::dispatchThreads(std::uint64_t(r.count) * 8);
        }
      }
      glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }
  }
  gl::checkErrors("octree.neighbours");
}

}  // namespace svo
