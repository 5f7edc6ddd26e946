// Octree build, counting step: marks, for every level 1..D-1, which cells hold a voxel
// fragment (one bit per cell) and counts each cell once. The counts size the node pool
// exactly before the level loop: level l + 1 has 8 nodes per occupied cell of level l.
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "shared/voxel_fragment.h"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = SVO_BIND_FRAGMENTS) readonly restrict buffer FragmentBuffer {
  VoxelFragment fragments[];
};
layout(std430, binding = SVO_BIND_OCCUPANCY_BITS) restrict buffer OccupancyBits { uint bits[]; };
layout(std430, binding = SVO_BIND_LEVEL_COUNTS) restrict buffer LevelCounts { uint occupied[]; };

uniform uint fragmentCount;
uniform uint depth;
uniform uint levelBitOffset[16];  // first bit of each level's grid
uniform uint clearBits;           // 1: clear the fragments' bits again instead of counting

void main() {
  uint i = svoThreadIndex();
  if (i >= fragmentCount) return;
  uvec3 p = svoUnpackPosition(fragments[i].position);
  for (uint l = 1u; l < depth; ++l) {
    uvec3 c = p >> (depth - l);
    uint side = 1u << l;
    uint bit = levelBitOffset[l] + (c.z * side + c.y) * side + c.x;
    uint mask = 1u << (bit & 31u);
    if (clearBits == 1u) {
      atomicAnd(bits[bit >> 5u], ~mask);
      continue;
    }
    uint old = atomicOr(bits[bit >> 5u], mask);
    if ((old & mask) == 0u) atomicAdd(occupied[l], 1u);
  }
}
