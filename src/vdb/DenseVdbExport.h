// The dense store as export input (export-vdb --store dense): per mip level, in the octree
// export's layout (level l = mip level D - l, cell (i, j, k) of that level; src/vdb/VdbExport.h),
// so that compare-vdb compares the two stores level by level. Needs the GL context the store
// was built in.
#pragma once

#include "dense/DenseStore.h"
#include "vdb/VdbExport.h"

namespace svo {

// Occupied cells of every level: bit 0 of the occupancy pyramid (a cell holds a voxel, the
// octree's occupied node). With `attributes`, per cell: albedo, normal and emission
// (premultiplied as the store holds them) and the isotropic opacity (albedo's a) at the leaf
// level; above it, the 2x2x2 box mean of the level below (the store keeps its voxel maps at
// level 0 only; the export makes their mips with the box the store's mipmap uses). With
// `radiance`, the mean of the six radiance textures' texels of that mip level (premultiplied
// radiance; their alpha is the directional opacity, not exported).
OctreeLevels denseLevels(const DenseStore& store, bool attributes, bool radiance);

}  // namespace svo
