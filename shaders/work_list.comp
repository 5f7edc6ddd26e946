// Building the dynamic update's work lists (DynamicValues): the nodes of one level whose
// values the update recomputes. Each mode (SVO_WORK_LIST_*, shared/work_list.h) appends
// nodes to the target list (SVO_BIND_WORK_LIST), once each: a bit per node (SVO_BIND_MARKS)
// says whether it is in the list already. One thread per source entry, except where noted.
//   KEPT:    the static nodes (below the watermark) of the source list, that is,
//            last frame's list: what last frame's dynamic content changed must be
//            recomputed now that it is gone;
//   LEAVES:  the leaf of each voxel fragment (one thread per fragment);
//   READERS: for each source node (the level below's changed list), every node of
//            this level whose mipmap reads it: its parent and the parent's neighbours
//            on its side of each axis (the 2x2x2 nodes whose lattice, extended by one
//            point into the neighbours' children, reaches the source node);
//   RING:    each source node and its 26 neighbours that have bricks;
//   CLEAR:   clears the bits of the target list's own entries (one thread each);
//   PREPARE: one thread writes the target list's indirect dispatch arguments.
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "lib/octree_neighbours.glsl"
#include "shared/work_list.h"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = SVO_BIND_FRAGMENTS) readonly restrict buffer FragmentBuffer {
  VoxelFragment fragments[];
};
layout(std430, binding = SVO_BIND_WORK_LIST) restrict buffer TargetList {
  WorkListHeader target;
  uint targetNodes[];
};
layout(std430, binding = SVO_BIND_SOURCE_LIST) readonly restrict buffer SourceList {
  WorkListHeader source;
  uint sourceNodes[];
};
layout(std430, binding = SVO_BIND_MARKS) restrict buffer Marks { uint marks[]; };

uniform uint mode;            // SVO_WORK_LIST_* (shared/work_list.h)
uniform uint level;            // the level of the target list's nodes
uniform uint staticNodeCount;  // nodes below the static watermark
uniform uint fragmentCount;    // SVO_WORK_LIST_LEAVES

void add(uint node) {
  if (node == SVO_NO_NEIGHBOUR || !hasBrick(node)) return;
  uint bit = 1u << (node & 31u);
  if ((atomicOr(marks[node >> 5u], bit) & bit) != 0u) return;
  uint k = atomicAdd(target.count, 1u);
  if (k < target.capacity) {
    targetNodes[k] = node;
  } else {
    atomicExchange(target.overflow, 1u);
  }
}

void main() {
  uint i = svoThreadIndex();
  if (mode == SVO_WORK_LIST_PREPARE) {
    if (i == 0u) target.dispatchArgs = uvec4(svoDispatchGroups(min(target.count, target.capacity)), 0u);
    return;
  }
  if (mode == SVO_WORK_LIST_CLEAR) {
    if (i >= min(target.count, target.capacity)) return;
    uint node = targetNodes[i];
    atomicAnd(marks[node >> 5u], ~(1u << (node & 31u)));
    return;
  }
  if (mode == SVO_WORK_LIST_LEAVES) {
    if (i >= fragmentCount) return;
    uint node = findNode(depth, ivec3(svoUnpackPosition(fragments[i].position) >> SVO_LEAF_VOXEL_SHIFT));
    if (node != SVO_NO_NEIGHBOUR && (nodes[node].child & SVO_NODE_LEAF) != 0u) add(node);
    return;
  }
  if (i >= min(source.count, source.capacity)) return;
  uint node = sourceNodes[i];
  if (mode == SVO_WORK_LIST_KEPT) {
    if (node < staticNodeCount) add(node);
  } else if (mode == SVO_WORK_LIST_READERS) {
    if (!hasBrick(node)) return;
    ivec3 child = ivec3(svoUnpackPosition(positions[node]));
    ivec3 parent = child >> 1;
    ivec3 side = 2 * (child & 1) - 1;  // -1 in a parent's lower half, +1 in its upper half
    for (int n = 0; n < 8; ++n) {
      ivec3 bits = ivec3(n & 1, (n >> 1) & 1, (n >> 2) & 1);
      add(findNode(level, parent + bits * side));
    }
  } else if (mode == SVO_WORK_LIST_RING) {
    if (!hasBrick(node)) return;
    uint around[27];
    gatherNeighbourhood(node, level, around);
    for (int n = 0; n < 27; ++n) add(around[n]);
  }
}
