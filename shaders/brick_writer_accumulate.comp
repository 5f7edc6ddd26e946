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
  atomicAdd(accumulators[base + 0u], int(a.x));
  atomicAdd(accumulators[base + 1u], int(a.y));
  atomicAdd(accumulators[base + 2u], int(a.z));
  atomicAdd(accumulators[base + 3u], int(a.w));
  atomicAdd(accumulators[base + 4u], n.x);
  atomicAdd(accumulators[base + 5u], n.y);
  atomicAdd(accumulators[base + 6u], n.z);
  atomicAdd(accumulators[base + 7u], e.x);
  atomicAdd(accumulators[base + 8u], e.y);
  atomicAdd(accumulators[base + 9u], e.z);
  atomicAdd(accumulators[base + 10u], 1);
  atomicExchange(accumulators[base + 11u], int(f.position));  // the same for all its fragments
}
