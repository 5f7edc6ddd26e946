// Octree neighbours: the six same-level neighbours (X+, X-, Y+, Y-, Z+, Z-) of every node,
// top-down from the parents' neighbours (Crassin & Green 2012). One thread per parent node
// of level `level` - 1 writes the pointers of its eight children at `level`. A child's
// neighbour is a sibling in the same tile, or a child of the parent's neighbour; none
// (0xFFFFFFFF) where that region is empty or outside the grid.
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "shared/octree.h"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = SVO_BIND_NODE_POOL) readonly restrict buffer NodePool {
  OctreeNode nodes[];
};
layout(std430, binding = SVO_BIND_NEIGHBOUR_POOL) restrict buffer NeighbourPool {
  uint neighbours[];
};

uniform uint level;        // the children's level (>= 1)
uniform uint parentStart;  // first tile of level - 1 (unused for level 1)
uniform uint parentNodes;  // nodes of level - 1 (1 for the root)

void writeChildren(uint parent, uint childTile) {
  for (uint c = 0u; c < 8u; ++c) {
    uint node = childTile * 8u + c;
    for (uint d = 0u; d < 6u; ++d) {
      uint axis = d >> 1u;
      bool positive = (d & 1u) == 0u;
      uint bit = 1u << axis;
      bool inside = positive ? (c & bit) == 0u : (c & bit) != 0u;
      uint result = SVO_NO_NEIGHBOUR;
      if (inside) {
        result = childTile * 8u + (c ^ bit);
      } else if (parent != SVO_NO_NEIGHBOUR) {
        uint np = neighbours[parent * 6u + d];
        if (np != SVO_NO_NEIGHBOUR && (nodes[np].child & SVO_NODE_SUBDIVIDE) != 0u) {
          result = (nodes[np].child & SVO_NODE_CHILD_MASK) * 8u + (c ^ bit);
        }
      }
      neighbours[node * 6u + d] = result;
    }
  }
}

void main() {
  uint i = svoThreadIndex();
  if (i >= parentNodes) return;
  if (level == 1u) {
    writeChildren(SVO_NO_NEIGHBOUR, 0u);  // the root has no neighbours
    return;
  }
  uint parent = parentStart * 8u + i;
  uint word = nodes[parent].child;
  if ((word & SVO_NODE_SUBDIVIDE) == 0u) return;
  writeChildren(parent, word & SVO_NODE_CHILD_MASK);
}
