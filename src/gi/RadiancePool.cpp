#include "gi/RadiancePool.h"

#include <algorithm>
#include <string>

#include "gl/TextureMemory.h"
#include "gl/Dispatch.h"
#include "gl/GlError.h"
#include "shared/bindings.h"
#include "shared/brick.h"
#include "shared/radiance.h"

namespace svo {

void RadiancePool::bindSamplers(GLuint firstUnit) const {
  for (GLuint d = 0; d < 6; ++d) glBindTextureUnit(firstUnit + d, directions[d].id());
}

void RadiancePool::bindImages(GLuint firstUnit, GLenum access) const {
  for (GLuint d = 0; d < 6; ++d) {
    glBindImageTexture(firstUnit + d, directions[d].id(), 0, GL_TRUE, 0, access,
                       GL_R11F_G11F_B10F);
  }
}

std::vector<PoolFigure> radiancePoolFigures(const RadiancePool& pool, const BrickPool& bricks) {
  std::uint64_t textures = 0;
  for (const gl::Texture& t : pool.directions) textures += measuredTextureBytes(t);
  const std::uint64_t interior = bricks.interiorBricks;
  const std::uint64_t leaves = bricks.used - std::min<std::uint64_t>(bricks.used, interior);
  return {{"radiance (6 directions)", textures, interior * 27 * 6 * 4},
          {"radiance leaf colour", measuredTextureBytes(pool.leafColour), leaves * 27 * 4},
          {"radiance injection", pool.injection.size(),
           (bricks.slotsPerBrick ? std::uint64_t(bricks.used) * SVO_VOXELS_PER_LEAF : bricks.voxelSlots) *
               SVO_INJECTION_WORDS * 4}};
}

RadianceBuilder::RadianceBuilder(const gl::ShaderLibrary& shaders)
    : leaves_(shaders.build("radiance.leaves", {"radiance_leaves.comp"})),
      mipmap_(shaders.build("radiance.mipmap", {"radiance_mipmap.comp"})),
      mipmapAboveLeaves_(shaders.build("radiance.mipmap.above_leaves", {"radiance_mipmap.comp"},
                                       {{"SVO_CHILDREN_ARE_LEAVES", "1"}})) {}

void RadianceBuilder::prepare(const Octree& octree, RadiancePool& pool) {
  const BrickPool& bricks = octree.bricks();
  const glm::uvec3 grid = bricks.grid;
  const RadianceLayers layers = radianceLayers(grid, bricks.interiorBricks, bricks.mixedFrom);
  if (grid != pool.grid || !pool.directions[0] || layers.directions != pool.directionLayers ||
      layers.leafLayer0 != pool.leafLayer0 || bricks.voxelSlots != pool.injectionSlots) {
    pool.grid = grid;
    pool.directionLayers = layers.directions;
    pool.leafLayer0 = layers.leafLayer0;
    static const char* names[6] = {"radiance.x+", "radiance.x-", "radiance.y+",
                                   "radiance.y-", "radiance.z+", "radiance.z-"};
    for (int d = 0; d < 6; ++d) {
      pool.directions[std::size_t(d)] = makePoolTexture(names[d], GL_R11F_G11F_B10F, pool.directionTexels());
    }
    pool.leafColour = makePoolTexture("radiance.leaf", GL_R11F_G11F_B10F, pool.leafTexels());
    // Per voxel slot of the voxel map (the occupied voxels, or 8 per brick).
    pool.injectionSlots = bricks.voxelSlots;
    pool.injection = gl::Buffer("radiance.injection",
                                std::size_t(std::max<std::uint32_t>(bricks.voxelSlots, 1)) *
                                    SVO_INJECTION_WORDS * sizeof(int));
    gl::checkErrors("radiance.allocate");
  }
  pool.injection.clearToZero();
}

void RadianceBuilder::run(const Octree& octree, RadiancePool& pool, Profiler& profiler) {
  const int D = octree.depth();
  const BrickPool& bricks = octree.bricks();
  auto scope = profiler.scope("radiance");
  {
    // Resolve and border transfer at once (radiance_leaves.comp); interior levels need no
    // transfer (radiance_mipmap.comp).
    auto s = profiler.scope("radiance.leaves");
    leaves_.use();
    glUniform3ui(leaves_.uniform("brickGrid"), bricks.grid.x, bricks.grid.y, bricks.grid.z);
    glUniform1ui(leaves_.uniform("level"), GLuint(D));
    glUniform1ui(leaves_.uniform("depth"), GLuint(D));
    glUniform1ui(leaves_.uniform("nodeCount"), GLuint(octree.nodeCount()));
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POOL, octree.nodePool().id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NEIGHBOUR_POOL,
                     octree.neighbourPool().id());
    glUniform1i(leaves_.uniform("neighbourPointers"), octree.neighbourPool() ? 1 : 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POSITIONS,
                     octree.nodePositions().id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_INJECTION, pool.injection.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_LEAF_VALUES, bricks.leafValues.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_VOXEL_MAP, bricks.voxelMap.id());
    glUniform1i(leaves_.uniform("leafLayerTexel0"), GLint(pool.leafLayer0 * 3));
    glBindImageTexture(SVO_IMG_RADIANCE_LEAF, pool.leafColour.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY,
                       GL_R11F_G11F_B10F);
    dispatchLevelNodes(octree, D, leaves_);
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
  }
  for (int level = D - 1; level >= 1; --level) {
    {
      auto s = profiler.scope("radiance.mipmap.level" + std::to_string(level));
      // The level above the leaves reads their colour times their opacity.
      const gl::Program& program = level == D - 1 ? mipmapAboveLeaves_ : mipmap_;
      program.use();
      glUniform1ui(program.uniform("level"), GLuint(level));
      glUniform1ui(program.uniform("depth"), GLuint(D));
      glUniform1ui(program.uniform("nodeCount"), GLuint(octree.nodeCount()));
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POOL, octree.nodePool().id());
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NEIGHBOUR_POOL,
                       octree.neighbourPool().id());
      glUniform1i(program.uniform("neighbourPointers"), octree.neighbourPool() ? 1 : 0);
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POSITIONS,
                       octree.nodePositions().id());
      glUniform1i(program.uniform("leafLayerTexel0"), GLint(pool.leafLayer0 * 3));
      pool.bindSamplers(SVO_TEX_RADIANCE_XP);
      glBindTextureUnit(SVO_TEX_RADIANCE_LEAF, pool.leafColour.id());
      glBindTextureUnit(SVO_TEX_RADIANCE_OPACITY, bricks.textures.opacity.id());
      pool.bindImages(SVO_IMG_RADIANCE_XP, GL_WRITE_ONLY);
      dispatchLevelNodes(octree, level, program);
      glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
    }
  }
  gl::checkErrors("radiance");
}

}  // namespace svo
