// Dynamic update, neighbours: the six neighbour pointers of the nodes in this update's new
// tiles, top-down one level at a time (like octree_neighbours.comp), and the pointers back
// from the static nodes next to them. One thread per candidate parent of level `level` - 1:
// a node of the update's new tiles there (mode 0, a tile range), or a static node the update
// changed (mode 1, the touched list). Parents whose children are static are left alone.
// A static node's pointer towards a new node was "none" before (that cell had no node), so
// every such pointer written is listed, and mode 2 sets them back to none at the start of the
// next update: one thread per listed pointer.
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "shared/octree.h"
#include "shared/work_list.h"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = SVO_BIND_NODE_POOL) readonly restrict buffer NodePool {
  OctreeNode nodes[];
};
layout(std430, binding = SVO_BIND_NEIGHBOUR_POOL) restrict buffer NeighbourPool {
  uint neighbours[];
};
layout(std430, binding = SVO_BIND_TOUCHED_NODES) readonly restrict buffer TouchedNodes {
  uint touched[];
};
layout(std430, binding = SVO_BIND_CHANGED) restrict buffer Changed {
  uint changedCount;
  uint changedCapacity;
  uint changedOverflow;
  uint changedPad;
  uint changed[];  // neighbour-pool word indices of static nodes
};

uniform uint mode;  // SVO_DYNAMIC_NEIGHBOURS_* (shared/work_list.h)
uniform uint level;            // the children's level (>= 2)
uniform uint threads;          // candidates (mode 0, 1) or changed pointers (mode 2)
uniform uint firstNode;        // mode 0: first candidate node
uniform uint parentTileStart;  // mode 1: the static tiles of level - 1
uniform uint parentTileEnd;
uniform uint staticTiles;      // tiles below the static watermark

void writeChildren(uint parent, uint childTile) {
  for (uint c = 0u; c < 8u; ++c) {
    uint node = childTile * 8u + c;
    for (uint d = 0u; d < 6u; ++d) {
      uint bit = 1u << (d >> 1u);
      bool inside = (d & 1u) == 0u ? (c & bit) == 0u : (c & bit) != 0u;
      uint result = SVO_NO_NEIGHBOUR;
      if (inside) {
        result = childTile * 8u + (c ^ bit);
      } else {
        uint np = neighbours[parent * 6u + d];
        if (np != SVO_NO_NEIGHBOUR && (nodes[np].child & SVO_NODE_SUBDIVIDE) != 0u) {
          result = (nodes[np].child & SVO_NODE_CHILD_MASK) * 8u + (c ^ bit);
        }
        // A static node on the other side: point it back here (its pointer was none).
        if (result != SVO_NO_NEIGHBOUR && result < staticTiles * 8u) {
          uint word = result * 6u + (d ^ 1u);
          neighbours[word] = node;
          uint k = atomicAdd(changedCount, 1u);
          if (k < changedCapacity) {
            changed[k] = word;
          } else {
            atomicExchange(changedOverflow, 1u);
          }
        }
      }
      neighbours[node * 6u + d] = result;
    }
  }
}

void main() {
  uint i = svoThreadIndex();
  if (i >= threads) return;
  if (mode == SVO_DYNAMIC_NEIGHBOURS_RESET) {
    neighbours[changed[i]] = SVO_NO_NEIGHBOUR;
    return;
  }
  uint parent = mode == SVO_DYNAMIC_NEIGHBOURS_NEW_TILES ? firstNode + i : touched[i];
  if (mode == SVO_DYNAMIC_NEIGHBOURS_TOUCHED && (parent / 8u < parentTileStart || parent / 8u >= parentTileEnd)) return;
  uint word = nodes[parent].child;
  if ((word & SVO_NODE_SUBDIVIDE) == 0u) return;
  uint tile = word & SVO_NODE_CHILD_MASK;
  if (tile < staticTiles) return;  // static children: their pointers are the static ones
  writeChildren(parent, tile);
}
