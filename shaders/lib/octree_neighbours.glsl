// Finding nodes next to a node: along the neighbour pointers, or by descent from the root.
// Needs the NodePool (binding 1), NeighbourPool (binding 5) and NodePositions (binding 8)
// buffers and the uniforms depth and nodeCount.
#include "shared/octree.h"
#include "shared/voxel_fragment.h"

layout(std430, binding = 1) readonly restrict buffer NodePool { OctreeNode nodes[]; };
layout(std430, binding = 5) readonly restrict buffer NeighbourPool { uint neighbours[]; };
layout(std430, binding = 8) readonly restrict buffer NodePositions { uint positions[]; };

uniform uint depth;
uniform uint nodeCount;

uint neighbourOf(uint node, uint axis, int delta) {
  if (delta == 0 || node == SVO_NO_NEIGHBOUR) return node;
  return neighbours[node * 6u + axis * 2u + (delta > 0 ? 0u : 1u)];
}

// The node of level `level` at cell q, by descent from the root; SVO_NO_NEIGHBOUR if the
// cell is outside the grid or lies in empty space.
uint findNode(uint level, ivec3 q) {
  int side = 1 << level;
  if (any(lessThan(q, ivec3(0))) || any(greaterThanEqual(q, ivec3(side)))) return SVO_NO_NEIGHBOUR;
  uvec3 p = uvec3(q) << (depth - level);  // a leaf position inside the cell
  uint node = svoChildIndex(p, depth, 0u);
  for (uint l = 1u; l < level; ++l) {
    uint word = nodes[node].child;
    uint tile = word & SVO_NODE_CHILD_MASK;
    if ((word & SVO_NODE_SUBDIVIDE) == 0u || tile == 0u || tile * 8u >= nodeCount) {
      return SVO_NO_NEIGHBOUR;
    }
    node = tile * 8u + svoChildIndex(p, depth, l);
  }
  return node;
}

// The node at offset `delta` (components -1, 0 or 1) from `node` of level `level`, along
// the neighbour pointers in any axis order, or, where every such path crosses empty space
// (cells that touch only diagonally), by descent from the root.
uint offsetNode(uint node, uint level, ivec3 delta) {
  const uvec3 orders[6] = uvec3[6](uvec3(0, 1, 2), uvec3(0, 2, 1), uvec3(1, 0, 2),
                                   uvec3(1, 2, 0), uvec3(2, 0, 1), uvec3(2, 1, 0));
  for (int k = 0; k < 6; ++k) {
    uint m = node;
    for (int j = 0; j < 3; ++j) m = neighbourOf(m, orders[k][j], delta[orders[k][j]]);
    if (m != SVO_NO_NEIGHBOUR) return m;
  }
  int axes = abs(delta.x) + abs(delta.y) + abs(delta.z);
  if (axes < 2) return SVO_NO_NEIGHBOUR;
  ivec3 own = ivec3(svoUnpackPosition(positions[node]));
  return findNode(level, own + delta);
}

bool hasBrick(uint node) {
  return node != SVO_NO_NEIGHBOUR &&
         (nodes[node].child & (SVO_NODE_SUBDIVIDE | SVO_NODE_LEAF)) != 0u;
}
