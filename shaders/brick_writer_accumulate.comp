// Leaf write, step 1: one thread per voxel fragment adds its values into its leaf's
// accumulator with integer atomics. Integer sums are exact, so the result does not depend
// on the order the fragments arrive in (unlike the RGBA8 moving average of Crassin & Green
// 2012, which depends on it).
#include "shared/dispatch.h"
#include "lib/brick_leaf.glsl"
#include "shared/voxel_fragment.h"

layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly restrict buffer FragmentBuffer { VoxelFragment fragments[]; };
layout(std430, binding = 1) readonly restrict buffer NodePool { OctreeNode nodes[]; };

uniform uint fragmentCount;
uniform uint depth;
uniform uint nodeCount;
// +1 adds the fragments; -1 takes them out again (a dynamic update removing last frame's).
uniform int weightSign;

void main() {
  uint i = svoThreadIndex();
  if (i >= fragmentCount) return;
  VoxelFragment f = fragments[i];
  uvec3 p = svoUnpackPosition(f.position);
  uint node = svoChildIndex(p, depth, 0u);
  for (uint l = 1u; l < depth; ++l) {
    uint tile = nodes[node].child & SVO_NODE_CHILD_MASK;
    if (tile == 0u || tile * 8u >= nodeCount) return;
    node = tile * 8u + svoChildIndex(p, depth, l);
  }
  if ((nodes[node].child & SVO_NODE_LEAF) == 0u) return;
  uint base = brickNumber(nodes[node].brick) * SVO_ACCUMULATOR_WORDS;
  // The fragment's stored values, as integers of their encodings.
  uvec4 a = uvec4(f.albedo & 255u, (f.albedo >> 8u) & 255u, (f.albedo >> 16u) & 255u, f.albedo >> 24u);
  ivec3 n = ivec3(int(f.normal << 24u) >> 24, int(f.normal << 16u) >> 24, int(f.normal << 8u) >> 24);
  ivec3 e = ivec3(round(svoUnpackRgb9e5(f.emission) * SVO_EMISSION_SCALE));
  atomicAdd(accumulators[base + 0u], weightSign * int(a.x));
  atomicAdd(accumulators[base + 1u], weightSign * int(a.y));
  atomicAdd(accumulators[base + 2u], weightSign * int(a.z));
  atomicAdd(accumulators[base + 3u], weightSign * int(a.w));
  atomicAdd(accumulators[base + 4u], weightSign * n.x);
  atomicAdd(accumulators[base + 5u], weightSign * n.y);
  atomicAdd(accumulators[base + 6u], weightSign * n.z);
  atomicAdd(accumulators[base + 7u], weightSign * e.x);
  atomicAdd(accumulators[base + 8u], weightSign * e.y);
  atomicAdd(accumulators[base + 9u], weightSign * e.z);
  atomicAdd(accumulators[base + 10u], weightSign);
  if (any(greaterThan(e, ivec3(0)))) atomicAdd(accumulators[base + 12u], weightSign);
  // The same for all its fragments; a subtraction leaves it (the next writer replaces it).
  if (weightSign > 0) atomicExchange(accumulators[base + 11u], int(f.position));
}
