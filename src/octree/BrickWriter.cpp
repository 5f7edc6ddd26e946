#include "octree/BrickWriter.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "gl/Dispatch.h"
#include "gl/GlError.h"
#include "octree/OctreeBuilder.h"
#include "shared/bindings.h"
#include "shared/brick.h"

namespace svo {

BrickWriter::BrickWriter(const gl::ShaderLibrary& shaders)
    : accumulate_(shaders.build("brick.write.accumulate", {"brick_writer_accumulate.comp"})),
      voxelMap_(shaders.build("brick.voxel_map", {"voxel_map.comp"})),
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
                      Profiler& profiler, VoxelSlots slots) {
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
  // The voxel map, and the leaf values with a slot for each voxel it gives one.
  gl::Buffer map;
  std::uint64_t slotCount = 0;
  if (slots == VoxelSlots::PerBrick) {
    map = makePerBrickVoxelMap(pool.capacity());
    slotCount = std::uint64_t(pool.capacity()) * SVO_VOXELS_PER_LEAF;
  } else {
    auto scope = profiler.scope("brick.voxel_map");
    map = gl::Buffer("bricks.voxel_map",
                     std::size_t(std::max<std::uint32_t>(pool.capacity(), 1)) * SVO_VOXEL_MAP_WORDS * 4);
    const std::uint32_t zero = 0;
    gl::Buffer counter("bricks.voxel_map.counter", sizeof zero, &zero);
    voxelMap_.use();
    glUniform1ui(voxelMap_.uniform("brickCount"), pool.capacity());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_LEAF_ACCUMULATORS,
                     octree.leafAccumulators().id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_VOXEL_MAP, map.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_VOXEL_SLOT_COUNTER, counter.id());
    gl::dispatchThreads(pool.capacity());
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    slotCount = counter.read<std::uint32_t>(1)[0];
    if (slotCount != voxels) {
      throw std::logic_error("the voxel map gave out " + std::to_string(slotCount) +
                             " slots for " + std::to_string(voxels) + " occupied voxels");
    }
  }
  gl::Buffer values = makeLeafValues(slotCount);
  if (glGetError() == GL_OUT_OF_MEMORY) {
    throw OctreeAllocationError("octree: out of GPU memory allocating the leaf values of " +
                                std::to_string(slotCount * SVO_LEAF_VALUE_WORDS * 4) + " bytes");
  }
  octree.edit("the leaf write", [&](Octree::Contents& c) {
    c.voxels = voxels;
    c.bricks.voxelMap = std::move(map);
    c.bricks.leafValues = std::move(values);
    c.bricks.voxelSlots = std::uint32_t(slotCount);
    c.bricks.slotsPerBrick = slots == VoxelSlots::PerBrick;
  });
  gl::checkErrors("brick.write");
}

}  // namespace svo
