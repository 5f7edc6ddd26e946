#include "octree/OctreePipeline.h"

#include "gl/TextureMemory.h"
#include "shared/brick.h"

namespace svo {

OctreePipeline::OctreePipeline(const gl::ShaderLibrary& shaders)
    : voxelize_(shaders),
      builder_(shaders),
      neighbours_(shaders),
      bricks_(shaders),
      writer_(shaders),
      border_(shaders),
      mipmapper_(shaders) {}

SparseVoxels OctreePipeline::build(const GpuGeometry& geometry, const Grid& grid, VoxelMode mode,
                                   Profiler& profiler, const OctreeBuildOptions& options) {
  SparseVoxels v;
  {
    const FragmentList fragments = voxelize_.run(geometry, grid, mode, profiler);
    v.fragmentCount = fragments.count;
    v.octree = builder_.build(fragments, profiler, options);
    buildValues(v.octree, {&fragments}, profiler, VoxelSlots::Occupied, options);
  }  // the fragment list goes here
  // Only the build needs these. The node positions stay: every border transfer needs them
  // (the radiance's after each light injection too). Without the neighbour pool the passes
  // that read a node's neighbourhood find it by descent (lib/octree_neighbours.glsl): a static
  // octree needs no pointers once built (an octree that dynamic updates change keeps them).
  v.octree.edit("the build's end", [](Octree::Contents& c) {
    c.leafAccumulators.reset();
    c.neighbourPool.reset();
  });
  return v;
}

void OctreePipeline::buildValues(Octree& octree, const std::vector<const FragmentList*>& lists,
                                 Profiler& profiler, VoxelSlots slots,
                                 const OctreeBuildOptions& options) {
  neighbours_.run(octree, profiler);
  bricks_.run(octree, profiler, options.brickPoolLimitBytes);
  writer_.run(octree, lists, profiler, slots);
  border_.run(octree, octree.depth(), profiler);
  mipmapper_.run(octree, profiler);
}

void OctreePipeline::attributes(Octree& octree, Profiler& profiler) {
  if (octree.bricks().textures.hasAttributes() || octree.bricks().used == 0) return;
  octree.edit("the attribute bricks", [](Octree::Contents& c) { makeAttributeTextures(c.bricks); });
  border_.attributes(octree, octree.depth(), profiler);
  mipmapper_.run(octree, profiler, true);
}

std::vector<PoolFigure> poolFigures(const SparseVoxels& v) {
  const Octree& o = v.octree;
  const BrickPool& b = o.bricks();
  std::vector<PoolFigure> pools;
  // Allocated: the buffers' sizes and the textures' sizes as the driver reports them;
  // used: the tiles and bricks handed out.
  pools.push_back({"node pool", o.nodePool().size(), o.nodePoolUsedBytes()});
  if (o.neighbourPool()) {  // a finished static build has released it
    pools.push_back({"neighbour pool", o.neighbourPoolBytes(),
                     std::uint64_t(o.tilesUsed()) * 8 * 6 * sizeof(std::uint32_t)});
  }
  pools.push_back({"node positions", o.nodePositions().size(),
                   std::uint64_t(o.tilesUsed()) * 8 * sizeof(std::uint32_t)});
  pools.push_back({"brick opacity", measuredTextureBytes(b.textures.opacity), b.usedTexels() * 4});
  // Per voxel slot: the occupied voxels (a static build; all used) or 8 per brick (a dynamic
  // scene's; those of the bricks handed out used).
  pools.push_back({"voxel map", b.voxelMap.size(), std::uint64_t(b.used) * SVO_VOXEL_MAP_WORDS * 4});
  pools.push_back({"leaf values", b.leafValues.size(),
                   (b.slotsPerBrick ? std::uint64_t(b.used) * SVO_VOXELS_PER_LEAF : b.voxelSlots) *
                       SVO_LEAF_VALUE_WORDS * 4});
  if (b.textures.hasAttributes()) {
    // Made on demand (OctreePipeline::attributes); no frame needs them.
    pools.push_back(
        {"brick albedo", measuredTextureBytes(b.textures.albedo), b.usedTexels() * 4});
    pools.push_back(
        {"brick normal", measuredTextureBytes(b.textures.normal), b.usedTexels() * 4});
    pools.push_back(
        {"brick emission", measuredTextureBytes(b.textures.emission), b.usedTexels() * 4});
  }
  return pools;
}

}  // namespace svo
