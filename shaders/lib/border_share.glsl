// The border transfer's sharing groups (see border_transfer.comp): a brick's boundary sample
// is duplicated in the bricks of the nodes that share that point (2 on a face, 4 on an edge,
// 8 at a corner). Needs lib/octree_neighbours.glsl.
#include "shared/brick.h"

// The brick origins (in texels) of the 27 nodes around `node` of `level` (offsets -1..1,
// index (dx + 1) + 3 (dy + 1) + 9 (dz + 1)); x < 0 where there is no node or no brick.
void gatherAround(uint node, uint level, out ivec3 around[27]) {
  uint m[27];
  gatherNeighbourhood(node, level, m);
  for (int n = 0; n < 27; ++n) {
    around[n] = hasBrick(m[n]) ? ivec3(svoUnpackBrick(nodes[m[n]].brick) * SVO_BRICK_SIZE) : ivec3(-1);
  }
}

// The sharing group of sample s (0..26) of the centre node. `span` is 1 on the axes on which
// the sample lies on the node's face. Member g (0..7) of the group is the node on side
// (g & 1, g >> 1 & 1, g >> 2 & 1) of the shared point (0 below it, 1 above it) on the spanned
// axes; g with a bit set on an axis the group does not span is not a member. For each
// member with a brick, member[g] is its index in `around` (0..26, as gatherAround orders
// them); for the others (and non-members) -1. Returns the number of members (1, 2, 4 or 8).
// Every duplicate of a point sees the same group in the same order, so sums over g in order
// give equal values in every duplicate.
int sharingMembers(int s, ivec3 around[27], out int member[8], out ivec3 span) {
  ivec3 o = ivec3(s % 3, (s / 3) % 3, s / 9) - 1;  // sample offset from the centre
  // This node's place in the group: 1 on axes where the other node is below (o < 0).
  ivec3 own = ivec3(lessThan(o, ivec3(0)));
  span = abs(o);
  for (int g = 0; g < 8; ++g) {
    member[g] = -1;
    ivec3 beta = ivec3(g & 1, (g >> 1) & 1, (g >> 2) & 1);
    if (any(greaterThan(beta, span))) continue;
    ivec3 delta = beta - own;
    int n = (delta.x + 1) + 3 * (delta.y + 1) + 9 * (delta.z + 1);
    if (around[n].x >= 0) member[g] = n;
  }
  return 1 << (span.x + span.y + span.z);
}
