// Octree build, flag step (Crassin & Green 2012): one thread per voxel fragment descends to
// the current level and marks the node that holds it: SVO_NODE_SUBDIVIDE above the leaves,
// SVO_NODE_LEAF at level D.
#include "lib/octree_build_common.glsl"

layout(local_size_x = 64) in;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= fragmentCount) return;
  uvec3 p = svoUnpackPosition(fragments[i].position);
  uint node = descend(p, level);
  if (node == 0xFFFFFFFFu) return;
  positions[node] = svoPackPosition(p >> (depth - level));  // every writer stores the same value
  if (level < depth) {
    atomicOr(nodes[node].child, SVO_NODE_SUBDIVIDE);
  } else if ((atomicOr(nodes[node].child, SVO_NODE_LEAF) & SVO_NODE_LEAF) == 0u) {
    atomicAdd(state.leafCount, 1u);  // counts each leaf once: the brick pool's size
  }
}
