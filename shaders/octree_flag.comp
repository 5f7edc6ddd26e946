// Octree build, flag step (Crassin & Green 2012): one thread per voxel fragment descends to
// the current level and marks the node that holds it: SVO_NODE_SUBDIVIDE above the leaves,
// SVO_NODE_LEAF at level L (the uniform depth; a leaf holds 2x2x2 voxels). A node newly marked for subdivision that has no child tile yet
// joins the allocate step's work list, so allocation costs what was flagged, not the level.
// In a dynamic update, a static node (below the watermark) that changes is also recorded,
// so that the next update can restore it.
#include "shared/dispatch.h"
#include "lib/octree_build_common.glsl"

layout(local_size_x = SVO_GROUP_SIZE) in;

void recordTouched(uint node) {
  if (node >= staticNodeCount) return;
  uint k = atomicAdd(state.touchedCount, 1u);
  if (k < state.touchedCapacity) {
    touched[k] = node;
  } else {
    atomicExchange(state.overflow, 1u);
  }
}

void main() {
  uint i = svoThreadIndex();
  if (i >= fragmentCount) return;
  uvec3 p = svoUnpackPosition(fragments[i].position) >> SVO_LEAF_VOXEL_SHIFT;  // its leaf
  uint node = descend(p, level);
  if (node == 0xFFFFFFFFu) return;
  positions[node] = svoPackPosition(p >> (depth - level));  // every writer stores the same value
  if (level < depth) {
    uint old = atomicOr(nodes[node].child, SVO_NODE_SUBDIVIDE);
    if ((old & SVO_NODE_SUBDIVIDE) != 0u) return;
    recordTouched(node);
    if ((old & SVO_NODE_CHILD_MASK) != 0u) return;
    uint k = atomicAdd(state.flaggedCount, 1u);
    if (k < state.flaggedCapacity) {
      flagged[k] = node;
    } else {
      atomicExchange(state.overflow, 1u);
    }
  } else if ((atomicOr(nodes[node].child, SVO_NODE_LEAF) & SVO_NODE_LEAF) == 0u) {
    atomicAdd(state.leafCount, 1u);  // counts each new leaf once: the brick pool's size
    recordTouched(node);
  }
}
