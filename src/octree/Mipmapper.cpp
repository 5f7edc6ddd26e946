#include "octree/Mipmapper.h"

#include <stdexcept>
#include <string>

#include "gl/Dispatch.h"
#include "gl/GlError.h"
#include "shared/bindings.h"

namespace svo {

Mipmapper::Mipmapper(const gl::ShaderLibrary& shaders)
    : program_(shaders.build("mipmap", {"mipmap.comp"})),
      listProgram_(shaders.build("mipmap.list", {"mipmap.comp"}, {{"SVO_NODE_LIST", "1"}})),
      attributes_(shaders.build("mipmap.attributes", {"mipmap.comp"},
                                {{"SVO_BRICK_ATTRIBUTES", "1"}})) {}

void Mipmapper::bind(const gl::Program& program, Octree& octree, int level) {
  const BrickPool& pool = octree.bricks();
  program.use();
  glUniform1ui(program.uniform("level"), GLuint(level));
  glUniform1ui(program.uniform("depth"), GLuint(octree.depth()));
  glUniform1ui(program.uniform("nodeCount"), GLuint(octree.nodeCount()));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POOL, octree.nodePool().id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NEIGHBOUR_POOL, octree.neighbourPool().id());
  glUniform1i(program.uniform("neighbourPointers"), octree.neighbourPool() ? 1 : 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POSITIONS, octree.nodePositions().id());
  // Reads the level below and writes this level's bricks, in the same textures.
  pool.textures.bindSamplers(SVO_TEX_VOXEL_ALBEDO);
  pool.textures.bindImages(SVO_IMG_BRICK_ALBEDO, GL_WRITE_ONLY);
}

void Mipmapper::run(Octree& octree, Profiler& profiler, bool attributes) {
  if (attributes && !octree.bricks().textures.hasAttributes()) {
    throw std::logic_error("mipmap: the attribute bricks were asked for but not made");
  }
  const gl::Program& program = attributes ? attributes_ : program_;
  for (int level = octree.depth() - 1; level >= 1; --level) {
    {
      auto scope = profiler.scope((attributes ? "mipmap.attributes.level" : "mipmap.level") +
                                  std::to_string(level));
      bind(program, octree, level);
      dispatchLevelNodes(octree, level, program);
      glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT |
                      GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    }
    gl::checkErrors("mipmap");
  }
}

void Mipmapper::filterList(Octree& octree, int level, const gl::Buffer& list,
                           Profiler& profiler) {
  {
    auto scope = profiler.scope("mipmap.level" + std::to_string(level));
    bind(listProgram_, octree, level);
    dispatchWorkList(list);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT |
                    GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  }
  gl::checkErrors("mipmap.list");
}

}  // namespace svo
