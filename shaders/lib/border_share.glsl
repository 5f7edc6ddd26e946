// The border transfer's sharing groups (see border_transfer.comp): a brick's boundary sample
// is duplicated in the bricks of the nodes that share that point (2 on a face, 4 on an edge,
// 8 at a corner). Needs lib/octree_neighbours.glsl.
#include "shared/brick.h"

// The brick origins (in texels) of the 27 nodes around `node` of `level` (offsets -1..1,
// index (dx + 1) + 3 (dy + 1) + 9 (dz + 1)); x < 0 where there is no node or no brick.
void gatherAround(uint node, uint level, out ivec3 around[27]) {
  for (int n = 0; n < 27; ++n) {
    ivec3 delta = ivec3(n % 3, (n / 3) % 3, n / 9) - 1;
    uint m = n == 13 ? node : offsetNode(node, level, delta);
    around[n] = hasBrick(m) ? ivec3(svoUnpackBrick(nodes[m].brick) * SVO_BRICK_SIZE) : ivec3(-1);
  }
}

// For sample s (0..26) of the centre node: the texels of the same point in every node of its
// sharing group that has a brick (returns how many), and the group's size in `members`.
// Nodes are visited in one fixed order, so every duplicate sums the same values.
int sharedTexels(int s, ivec3 around[27], out ivec3 texels[8], out int members) {
  ivec3 o = ivec3(s % 3, (s / 3) % 3, s / 9) - 1;  // sample offset from the centre
  // The group spans, on each axis with o != 0, this node and the one towards o. This node's
  // place in the group: 1 on axes where the other node is below (o < 0).
  ivec3 own = ivec3(lessThan(o, ivec3(0)));
  ivec3 span = abs(o);
  members = 0;
  int found = 0;
  for (int g = 0; g < 8; ++g) {
    texels[g] = ivec3(0);
    ivec3 beta = ivec3(g & 1, (g >> 1) & 1, (g >> 2) & 1);
    if (any(greaterThan(beta, span))) continue;
    ++members;
    ivec3 delta = beta - own;
    ivec3 other = around[(delta.x + 1) + 3 * (delta.y + 1) + 9 * (delta.z + 1)];
    if (other.x < 0) continue;
    // The shared point seen from the other node: this node's sample o, moved by two per node.
    texels[found++] = other + o - 2 * delta + 1;
  }
  return found;
}
