#include "gi/RadianceBounce.h"

#include "gl/Dispatch.h"
#include "gl/GlError.h"
#include "shared/bindings.h"

namespace svo {

RadianceBounce::RadianceBounce(const gl::ShaderLibrary& shaders)
    : program_(shaders.build("radiance.bounce", {"radiance_bounce.comp"})) {}

void RadianceBounce::gather(const Octree& octree, RadiancePool& pool, const ConeSettings& cones,
                            Profiler& profiler) {
  const BrickPool& bricks = octree.bricks();
  {
    auto scope = profiler.scope("radiance.bounce");
    ConeTracer::bind(program_, octree, pool, cones);
    glUniform3ui(program_.uniform("brickGrid"), bricks.grid.x, bricks.grid.y, bricks.grid.z);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POSITIONS,
                     octree.nodePositions().id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_INJECTION, pool.injection.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_LEAF_VALUES, bricks.leafValues.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_VOXEL_MAP, bricks.voxelMap.id());
    dispatchLevelNodes(octree, octree.depth(), program_);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  }
  gl::checkErrors("radiance.bounce");
}

}  // namespace svo
