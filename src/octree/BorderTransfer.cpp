#include "octree/BorderTransfer.h"

#include <stdexcept>
#include <string>

#include "gl/Dispatch.h"
#include "gl/GlError.h"
#include "shared/bindings.h"

namespace svo {

BorderTransfer::BorderTransfer(const gl::ShaderLibrary& shaders)
    : centres_(shaders.build("border.transfer.centres", {"border_transfer.comp"},
                             {{"SVO_BORDER_CENTRES", "1"}})),
      centresList_(shaders.build("border.transfer.centres.list", {"border_transfer.comp"},
                                 {{"SVO_BORDER_CENTRES", "1"}, {"SVO_NODE_LIST", "1"}})),
      program_(shaders.build("border.transfer", {"border_transfer.comp"})),
      listProgram_(shaders.build("border.transfer.list", {"border_transfer.comp"},
                                 {{"SVO_NODE_LIST", "1"}})),
      attributes_(shaders.build("border.transfer.attributes", {"border_transfer.comp"},
                                {{"SVO_BRICK_ATTRIBUTES", "1"}})) {}

void BorderTransfer::bind(const gl::Program& program, Octree& octree, int level,
                          bool accumulators) {
  if (accumulators && !octree.leafAccumulators()) {
    // They hold every leaf's own values; a finished static build has released them.
    throw std::logic_error(
        "border transfer: the octree has no leaf accumulators (released "
        "after its build); run the leaf write first");
  }
  const BrickPool& pool = octree.bricks();
  program.use();
  glUniform1ui(program.uniform("level"), GLuint(level));
  glUniform1ui(program.uniform("depth"), GLuint(octree.depth()));
  glUniform1ui(program.uniform("nodeCount"), GLuint(octree.nodeCount()));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POOL, octree.nodePool().id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NEIGHBOUR_POOL, octree.neighbourPool().id());
  glUniform1i(program.uniform("neighbourPointers"), octree.neighbourPool() ? 1 : 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POSITIONS, octree.nodePositions().id());
  glUniform3ui(program.uniform("brickGrid"), pool.grid.x, pool.grid.y, pool.grid.z);
  if (accumulators) {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_LEAF_ACCUMULATORS,
                     octree.leafAccumulators().id());
  }
  // The first step writes the leaf values, the second reads them.
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_LEAF_VALUES, pool.leafValues.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_VOXEL_MAP, pool.voxelMap.id());
  pool.textures.bindImages(SVO_IMG_BRICK_ALBEDO, GL_WRITE_ONLY);
}

void BorderTransfer::run(Octree& octree, int level, Profiler& profiler) {
  {
    auto scope = profiler.scope("border.transfer.level" + std::to_string(level));
    bind(centres_, octree, level, true);
    dispatchLevelNodes(octree, level, centres_);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    bind(program_, octree, level, true);
    dispatchLevelNodes(octree, level, program_);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT |
                    GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  }
  gl::checkErrors("border.transfer");
}

void BorderTransfer::runList(Octree& octree, int level, const gl::Buffer& list,
                             Profiler& profiler) {
  {
    auto scope = profiler.scope("border.transfer.level" + std::to_string(level));
    bind(centresList_, octree, level, true);
    dispatchWorkList(list);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    bind(listProgram_, octree, level, true);
    dispatchWorkList(list);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT |
                    GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  }
  gl::checkErrors("border.transfer.list");
}

void BorderTransfer::attributes(Octree& octree, int level, Profiler& profiler) {
  if (!octree.bricks().textures.hasAttributes()) {
    throw std::logic_error("border transfer: the attribute bricks were asked for but not made");
  }
  {
    auto scope = profiler.scope("border.attributes.level" + std::to_string(level));
    bind(attributes_, octree, level, false);
    dispatchLevelNodes(octree, level, attributes_);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT |
                    GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  }
  gl::checkErrors("border.attributes");
}

}  // namespace svo
