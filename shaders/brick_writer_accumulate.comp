// Leaf write, step 1: one thread per voxel fragment adds its values into its leaf's
// voxel's accumulator (one per voxel of a leaf) with integer atomics. Integer sums are exact, so the result does not depend
// on the order the fragments arrive in (unlike the RGBA8 moving average of Crassin & Green
// 2012, which depends on it).
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "lib/brick_leaf.glsl"
#include "shared/voxel_fragment.h"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = SVO_BIND_FRAGMENTS) readonly restrict buffer FragmentBuffer {
  VoxelFragment fragments[];
};
layout(std430, binding = SVO_BIND_NODE_POOL) readonly restrict buffer NodePool {
  OctreeNode nodes[];
};

// The occupied voxels: a voxel counts when its first fragment arrives (and stops when its
// last is taken out).
layout(std430, binding = SVO_BIND_LEVEL_COUNTS) restrict buffer VoxelCount { uint voxelCount; };

uniform uint fragmentCount;
uniform uint depth;
uniform uint nodeCount;
// +1 adds the fragments; -1 takes them out again (a dynamic update removing last frame's).
uniform int weightSign;

void main() {
  uint i = svoThreadIndex();
  if (i >= fragmentCount) return;
  VoxelFragment f = fragments[i];
  uvec3 v = svoUnpackPosition(f.position);
  uvec3 p = v >> SVO_LEAF_VOXEL_SHIFT;  // its leaf; the voxel's slot in it below
  uint node = svoChildIndex(p, depth, 0u);
  for (uint l = 1u; l < depth; ++l) {
    uint tile = nodes[node].child & SVO_NODE_CHILD_MASK;
    if (tile == 0u || tile * 8u >= nodeCount) return;
    node = tile * 8u + svoChildIndex(p, depth, l);
  }
  if ((nodes[node].child & SVO_NODE_LEAF) == 0u) return;
  int before = leafAccumulate(
      (brickNumber(nodes[node].brick) * SVO_VOXELS_PER_LEAF + svoVoxelSlot(v)) * SVO_ACCUMULATOR_WORDS, f,
      weightSign);
  if (weightSign > 0 && before == 0) atomicAdd(voxelCount, 1u);
  if (weightSign < 0 && before == 1) atomicAdd(voxelCount, 0xFFFFFFFFu);
}
