// The voxel map of a static build (shared/brick.h, svoVoxelIndex): one thread per brick of the
// pool sets the mask of its leaf's voxels that the leaf write gave fragments to and takes that
// many slots of the leaf values and injection sums from the counter. Interior bricks (their
// accumulators are zero) and the unused bricks take none. The slots' order follows the
// threads' and does not matter: every reader goes through the map.
#include "shared/bindings.h"
#include "shared/brick.h"
#include "shared/dispatch.h"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = SVO_BIND_LEAF_ACCUMULATORS) readonly restrict buffer LeafAccumulators {
  int accumulators[];
};
layout(std430, binding = SVO_BIND_VOXEL_MAP) writeonly restrict buffer VoxelMap { uvec2 voxelMap[]; };
layout(std430, binding = SVO_BIND_VOXEL_SLOT_COUNTER) restrict buffer SlotCounter { uint slots; };

uniform uint brickCount;  // the pool's capacity

void main() {
  uint brick = svoThreadIndex();
  if (brick >= brickCount) return;
  uint mask = 0u;
  for (uint slot = 0u; slot < SVO_VOXELS_PER_LEAF; ++slot) {
    // Word 10: the voxel's fragment count.
    if (accumulators[(brick * SVO_VOXELS_PER_LEAF + slot) * SVO_ACCUMULATOR_WORDS + 10u] > 0) mask |= 1u << slot;
  }
  uint base = mask == 0u ? 0u : atomicAdd(slots, uint(bitCount(mask)));
  voxelMap[brick] = uvec2(base, mask);
}
