// Octree build, allocate step: one thread per node of the current level reserves a child
// tile for each flagged node with an atomic counter. Never writes past the pool: a node that
// finds the pool full sets the overflow flag instead.
#include "lib/octree_build_common.glsl"

layout(local_size_x = 64) in;

void main() {
  uint count = (state.levelEnd[level] - state.levelStart[level]) * 8u;
  uint i = gl_GlobalInvocationID.x;
  if (i >= count) return;
  uint node = state.levelStart[level] * 8u + i;
  uint word = nodes[node].child;
  if ((word & SVO_NODE_SUBDIVIDE) == 0u) return;
  uint tile = atomicAdd(state.tileCounter, 1u);
  if (tile >= state.tileCapacity) {
    atomicExchange(state.overflow, 1u);
    return;
  }
  nodes[node].child = SVO_NODE_SUBDIVIDE | tile;
}
