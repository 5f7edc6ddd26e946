// Finding nodes next to a node: along the neighbour pointers, or by descent from the root.
// Declares the NodePool, NeighbourPool and NodePositions buffers (shared/bindings.h); needs
// the uniforms depth and nodeCount, and neighbourPointers: 1 where the octree keeps its
// neighbour pool (the build, an octree that dynamic updates change), 0 where it has released
// it (a finished static build: docs/octree.md, "Neighbours"), so that every node is found by
// descent; the nodes found are the same either way.
#include "shared/bindings.h"
#include "shared/octree.h"
#include "shared/voxel_fragment.h"

layout(std430, binding = SVO_BIND_NODE_POOL) readonly restrict buffer NodePool {
  OctreeNode nodes[];
};
layout(std430, binding = SVO_BIND_NEIGHBOUR_POOL) readonly restrict buffer NeighbourPool {
  uint neighbours[];
};
layout(std430, binding = SVO_BIND_NODE_POSITIONS) readonly restrict buffer NodePositions {
  uint positions[];
};

uniform uint depth;
uniform uint nodeCount;
uniform int neighbourPointers;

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

// The 27 nodes around `node` of `level` (offsets -1..1, index (dx + 1) + 3 (dy + 1) +
// 9 (dz + 1)); SVO_NO_NEIGHBOUR where the cell is outside the grid or in empty space. The
// nodes with k non-zero offsets are found one neighbour pointer away from those with k - 1
// (already found, by a pointer or a descent), so the steps along the pointers are shared; a
// node that no such step reaches (cells that touch only diagonally across empty space) is
// found by descent from the root. A corner costs one pointer read, not one per axis order.
// Without the neighbour pool: the 27 cells lie under at most 2 x 2 x 2 parents, each found
// once by descent; a cell is then its parent's child (as octree_neighbours.comp builds the
// pointers: a node exists where its parent is subdivided).
void gatherByDescent(uint node, uint level, ivec3 own, out uint around[27]) {
  if (level <= 1u) {
    for (int n = 0; n < 27; ++n) around[n] = findNode(level, own + ivec3(n % 3, (n / 3) % 3, n / 9) - 1);
    around[13] = node;
    return;
  }
  ivec3 lo = (own - 1) >> 1;  // the lowest parent cell (sign-extending: -1 outside the grid)
  uint parents[8];
  for (int b = 0; b < 8; ++b) parents[b] = findNode(level - 1u, lo + ivec3(b & 1, (b >> 1) & 1, (b >> 2) & 1));
  int side = 1 << level;
  for (int n = 0; n < 27; ++n) {
    ivec3 q = own + ivec3(n % 3, (n / 3) % 3, n / 9) - 1;
    around[n] = SVO_NO_NEIGHBOUR;
    if (any(lessThan(q, ivec3(0))) || any(greaterThanEqual(q, ivec3(side)))) continue;
    ivec3 b = (q >> 1) - lo;
    uint parent = parents[b.x + 2 * b.y + 4 * b.z];
    if (parent == SVO_NO_NEIGHBOUR) continue;
    uint word = nodes[parent].child;
    uint tile = word & SVO_NODE_CHILD_MASK;
    if ((word & SVO_NODE_SUBDIVIDE) == 0u || tile == 0u || tile * 8u >= nodeCount) continue;
    around[n] = tile * 8u + svoChildIndex(uvec3(q) << (depth - level), depth, level - 1u);
  }
  around[13] = node;
}

void gatherNeighbourhood(uint node, uint level, out uint around[27]) {
  ivec3 own = ivec3(svoUnpackPosition(positions[node]));
  if (neighbourPointers == 0) {
    gatherByDescent(node, level, own, around);
    return;
  }
  for (int n = 0; n < 27; ++n) around[n] = SVO_NO_NEIGHBOUR;
  around[13] = node;
  for (int k = 1; k <= 3; ++k) {
    for (int n = 0; n < 27; ++n) {
      ivec3 delta = ivec3(n % 3, (n / 3) % 3, n / 9) - 1;
      ivec3 off = abs(delta);
      if (off.x + off.y + off.z != k) continue;
      uint m = SVO_NO_NEIGHBOUR;
      for (int axis = 0; axis < 3 && m == SVO_NO_NEIGHBOUR; ++axis) {
        if (delta[axis] == 0) continue;
        ivec3 from = delta;
        from[axis] = 0;
        uint p = around[(from.x + 1) + 3 * (from.y + 1) + 9 * (from.z + 1)];
        if (p != SVO_NO_NEIGHBOUR) m = neighbourOf(p, uint(axis), delta[axis]);
      }
      if (m == SVO_NO_NEIGHBOUR && k >= 2) m = findNode(level, own + delta);
      around[n] = m;
    }
  }
}

bool hasBrick(uint node) {
  return node != SVO_NO_NEIGHBOUR &&
         (nodes[node].child & (SVO_NODE_SUBDIVIDE | SVO_NODE_LEAF)) != 0u;
}
