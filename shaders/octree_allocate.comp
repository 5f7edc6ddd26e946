// Octree build, allocate step: one thread per node the flag step newly marked reserves a
// child tile with an atomic counter. Never writes past the pool: a node that finds the pool
// full sets the overflow flag instead.
#include "shared/dispatch.h"
#include "lib/octree_build_common.glsl"

layout(local_size_x = SVO_GROUP_SIZE) in;

void main() {
  uint i = svoThreadIndex();
  if (i >= min(state.flaggedCount, state.flaggedCapacity)) return;
  uint node = flagged[i];
  uint tile = atomicAdd(state.tileCounter, 1u);
  if (tile >= state.tileCapacity) {
    atomicExchange(state.overflow, 1u);
    return;
  }
  nodes[node].child = SVO_NODE_SUBDIVIDE | tile;
}
