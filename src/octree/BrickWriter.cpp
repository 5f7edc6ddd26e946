#include "octree/BrickWriter.h"

#include <utility>

#include "gl/Dispatch.h"
#include "gl/GlError.h"
#include "shared/bindings.h"
#include "shared/brick.h"

namespace svo {

BrickWriter::BrickWriter(const gl::ShaderLibrary& shaders)
    : accumulate_(shaders.build("brick.write.accumulate", {"brick_writer_accumulate.comp"})),
      voxelCount_("bricks.voxel.count", sizeof(std::uint32_t)) {}

void BrickWriter::accumulate(Octree& octree, const FragmentList& list, int sign) {
  if (list.count == 0) return;
  const BrickPool& pool = octree.bricks();
  accumulate_.use();
  glUniform1ui(accumulate_.uniform("depth"), GLuint(octree.depth()));
  glUniform1ui(accumulate_.uniform("nodeCount"), GLuint(octree.nodeCount()));
  glUniform1i(accumulate_.uniform("weightSign"), sign);
  glUniform3ui(accumulate_.uniform("brickGrid"), pool.grid.x, pool.grid.y, pool.grid.z);
  glUniform1ui(accumulate_.uniform("fragmentCount"), list.count);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_FRAGMENTS, list.buffer.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POOL, octree.nodePool().id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_LEAF_ACCUMULATORS,
                   octree.leafAccumulators().id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_LEVEL_COUNTS, voxelCount_.id());
  gl::dispatchThreads(list.count);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

void BrickWriter::run(Octree& octree, const std::vector<const FragmentList*>& lists,
                      Profiler& profiler) {
  const BrickPool& pool = octree.bricks();
  gl::Buffer accumulators("bricks.accumulators", std::size_t(pool.capacity()) * SVO_VOXELS_PER_LEAF *
                                                     SVO_ACCUMULATOR_WORDS * sizeof(int));
  accumulators.clearToZero();
  voxelCount_.clearToZero();
  octree.edit("the leaf write",
              [&](Octree::Contents& c) { c.leafAccumulators = std::move(accumulators); });
  {
    auto scope = profiler.scope("brick.write");
    for (const FragmentList* list : lists) accumulate(octree, *list, +1);
  }
  const std::uint32_t voxels = voxelCount_.read<std::uint32_t>(1)[0];
  octree.edit("the leaf write", [&](Octree::Contents& c) { c.voxels = voxels; });
  gl::checkErrors("brick.write");
}

}  // namespace svo
