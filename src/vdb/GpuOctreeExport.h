// The GPU octree as export input: downloads the node pool and the brick textures of a built
// octree and turns them into the same per-level cells and brick centre samples that
// referenceLevels() makes of the CPU reference, so that both go through writeVdb. Needs the GL
// context the octree was built in.
#pragma once

#include <cstdint>
#include <vector>

#include "gi/RadiancePool.h"
#include "octree/Octree.h"
#include "vdb/VdbExport.h"

namespace svo {

// The occupied nodes of levels 1..L (subdivided nodes above the leaf level, leaves at it),
// found by walking the node pool from tile 0 (enumerateNodePoolIndexed), and when `attributes`
// the centre sample of each one's brick in the albedo, normal and emission textures; and level
// D = L + 1, the voxels (a leaf holds 2x2x2), from the leaf values, each with its own values.
// Level D needs the leaf values: VdbError for an octree with leaves and no bricks. Throws
// VdbError naming the problem when the pool is corrupt, a brick lies outside the brick pool,
// or `attributes` is asked of an octree without bricks.
// With `radiance` (its light injected and filtered), the centres also carry the mean of its six
// directions.
// With `attributes` the octree must have its attribute bricks (OctreePipeline::attributes).
OctreeLevels gpuOctreeLevels(const Octree& octree, bool attributes,
                             const RadiancePool* radiance = nullptr);

// The packed positions of the GPU octree's occupied voxels (sorted; the voxels of its leaves
// that have opacity, from the leaf values), for checkLeafBounds. Throws VdbError when the
// octree has no leaf values.
std::vector<std::uint32_t> gpuVoxelPositions(const Octree& octree);

}  // namespace svo
