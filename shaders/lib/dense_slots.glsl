// The dense store's occupied voxels (shaders/shared/dense.h): the slot list, the index image
// and the bounds every pass checks before it writes.
#include "shared/bindings.h"
#include "shared/dense.h"
#include "shared/voxel_fragment.h"

layout(std430, binding = SVO_BIND_DENSE_VOXELS) restrict buffer DenseVoxels {
  uint voxelCount;  // slots handed out (may exceed slotCapacity: an overflow, reported)
  uint voxels[];    // packed position of each slot
};

uniform uint slotCapacity;  // slots the buffers hold
uniform uint resolution;    // N, texels per axis of level 0

bool insideGrid(uvec3 p) { return all(lessThan(p, uvec3(resolution))); }
