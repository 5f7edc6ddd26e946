// Leaf bricks and their border transfer. One thread per leaf node writes its 3x3x3 brick:
// the centre sample holds the leaf's own mean, and every sample on the brick's boundary,
// which neighbouring bricks duplicate, holds the average over all nodes that share that
// point (2 on a face, 4 on an edge, 8 at a corner), empty nodes counting as 0. The nodes
// are found along the neighbour pointers and summed in one fixed order, so every brick that
// holds a duplicated sample computes the same value.
#include "lib/brick_leaf.glsl"
#include "shared/voxel_fragment.h"

layout(local_size_x = 64) in;

layout(std430, binding = 1) readonly restrict buffer NodePool { OctreeNode nodes[]; };
layout(std430, binding = 5) readonly restrict buffer NeighbourPool { uint neighbours[]; };
layout(rgba8, binding = 0) writeonly restrict uniform image3D albedoBricks;
layout(rgba8, binding = 1) writeonly restrict uniform image3D normalBricks;
layout(rgba16f, binding = 2) writeonly restrict uniform image3D emissionBricks;

uniform uint leafStart;  // first tile of the leaf level
uniform uint leafNodes;  // nodes of the leaf level
uniform uint depth;
uniform uint nodeCount;

// The leaf at position q, by descent from the root; SVO_NO_NEIGHBOUR if it does not exist.
uint findLeaf(ivec3 q) {
  int side = 1 << depth;
  if (any(lessThan(q, ivec3(0))) || any(greaterThanEqual(q, ivec3(side)))) return SVO_NO_NEIGHBOUR;
  uvec3 p = uvec3(q);
  uint node = svoChildIndex(p, depth, 0u);
  for (uint l = 1u; l < depth; ++l) {
    uint word = nodes[node].child;
    uint tile = word & SVO_NODE_CHILD_MASK;
    if ((word & SVO_NODE_SUBDIVIDE) == 0u || tile == 0u || tile * 8u >= nodeCount) {
      return SVO_NO_NEIGHBOUR;
    }
    node = tile * 8u + svoChildIndex(p, depth, l);
  }
  return node;
}

uint neighbourOf(uint node, uint axis, int delta) {
  if (delta == 0 || node == SVO_NO_NEIGHBOUR) return node;
  return neighbours[node * 6u + axis * 2u + (delta > 0 ? 0u : 1u)];
}

// The node at offset `delta` (each component -1, 0 or 1) from `node` at `position`, reached
// along the neighbour pointers in any axis order, or, where every such path crosses empty
// space (two occupied cells touching only diagonally), by descent from the root.
uint offsetNode(uint node, ivec3 position, ivec3 delta) {
  const uvec3 orders[6] = uvec3[6](uvec3(0, 1, 2), uvec3(0, 2, 1), uvec3(1, 0, 2),
                                   uvec3(1, 2, 0), uvec3(2, 0, 1), uvec3(2, 1, 0));
  for (int k = 0; k < 6; ++k) {
    uint m = node;
    for (int j = 0; j < 3; ++j) m = neighbourOf(m, orders[k][j], delta[orders[k][j]]);
    if (m != SVO_NO_NEIGHBOUR) return m;
  }
  int axes = abs(delta.x) + abs(delta.y) + abs(delta.z);
  return axes >= 2 ? findLeaf(position + delta) : SVO_NO_NEIGHBOUR;
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= leafNodes) return;
  uint node = leafStart * 8u + i;
  if ((nodes[node].child & SVO_NODE_LEAF) == 0u) return;
  ivec3 origin = ivec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE);
  // The leaf's position, recorded by the accumulate step.
  uint base = brickNumber(nodes[node].brick) * SVO_ACCUMULATOR_WORDS;
  ivec3 position = ivec3(svoUnpackPosition(uint(accumulators[base + 11u])));
  for (int s = 0; s < 27; ++s) {
    ivec3 o = ivec3(s % 3, (s / 3) % 3, s / 9) - 1;  // sample offset from the centre
    // The sharing group spans, on each axis with o != 0, this node and the one towards o.
    // Own place in the group: 1 on axes where the other node is below (o < 0), else 0.
    ivec3 own = ivec3(lessThan(o, ivec3(0)));
    ivec3 span = abs(o);
    LeafValue sum;
    sum.albedo = vec4(0.0);
    sum.normal = vec4(0.0);
    sum.emission = vec4(0.0);
    int members = 0;
    for (int g = 0; g < 8; ++g) {
      ivec3 beta = ivec3(g & 1, (g >> 1) & 1, (g >> 2) & 1);
      if (any(greaterThan(beta, span))) continue;
      ++members;
      uint m = offsetNode(node, position, beta - own);
      if (m == SVO_NO_NEIGHBOUR || (nodes[m].child & SVO_NODE_LEAF) == 0u) continue;
      LeafValue v = leafMean(nodes[m].brick);
      sum.albedo += v.albedo;
      sum.normal += v.normal;
      sum.emission += v.emission;
    }
    float w = 1.0 / float(members);
    ivec3 texel = origin + o + 1;
    imageStore(albedoBricks, texel, sum.albedo * w);
    imageStore(normalBricks, texel, sum.normal * w);
    imageStore(emissionBricks, texel, sum.emission * w);
  }
}
