// The voxel map (shared/brick.h, svoVoxelIndex): which of a brick's 8 voxel slots have values,
// and where they lie in the leaf values and the injection sums.
#include "shared/bindings.h"
#include "shared/brick.h"

layout(std430, binding = SVO_BIND_VOXEL_MAP) readonly restrict buffer VoxelMap { uvec2 voxelMap[]; };

// The index of voxel `slot` (svoVoxelSlot) of brick number `brick`, or SVO_NO_VOXEL.
uint voxelIndex(uint brick, uint slot) { return svoVoxelIndex(voxelMap[brick], slot); }
