// Dense store, fill step 3: one thread per voxel fragment adds its values to its voxel's
// slot with the octree leaf write's integer accumulation (lib/brick_leaf.glsl), so the two
// stores' voxels are the same exact, order-independent means.
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "lib/dense_slots.glsl"
#include "lib/brick_leaf.glsl"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = SVO_BIND_FRAGMENTS) readonly restrict buffer FragmentBuffer {
  VoxelFragment fragments[];
};
layout(r32ui, binding = SVO_IMG_DENSE_INDEX) readonly restrict uniform uimage3D denseIndex;

uniform uint fragmentCount;

void main() {
  uint i = svoThreadIndex();
  if (i >= fragmentCount) return;
  VoxelFragment f = fragments[i];
  uvec3 p = svoUnpackPosition(f.position);
  if (!insideGrid(p)) return;
  uint index = imageLoad(denseIndex, ivec3(p)).r;
  if (index == 0u || index > min(voxelCount, slotCapacity)) return;
  leafAccumulate((index - 1u) * SVO_ACCUMULATOR_WORDS, f, 1);
}
