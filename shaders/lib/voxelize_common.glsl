// Bindings shared by the voxelization stages.
#include "shared/tri_box_overlap.h"
#include "shared/voxelize_params.h"

layout(std140, binding = 0) uniform VoxelizeParamsBlock { VoxelizeParams params; };

// Swizzle so that the dominant axis becomes z: x-dominant -> (y, z, x), y-dominant ->
// (z, x, y), z-dominant -> (x, y, z); and back.
vec3 swizzleToDominant(vec3 p, uint axis) {
  return axis == 0u ? p.yzx : (axis == 1u ? p.zxy : p);
}
vec3 swizzleFromDominant(vec3 p, uint axis) {
  return axis == 0u ? p.zxy : (axis == 1u ? p.yzx : p);
}
