// The lattice of children's samples that a subdivided node's brick is filtered from
// (mipmapping): the 5x5x5 points of its eight children's bricks, extended by one point on
// every side into the children of the neighbouring nodes, so that the samples on the node's
// faces, edges and corners see the whole filter kernel, as the samples inside do.
// Lattice point a (-1..5 per axis, in halves of a child from the node's lower corner) lies in
// child cell floor(a / 2) for odd a, and on the face between cells a / 2 - 1 and a / 2 for
// even a (equal values in both after the child level is final). Child cells run -1..2 per
// axis; those outside the node are the adjacent children of its 26 neighbours. Cells without
// a brick (empty space, outside the grid) read 0. Needs lib/octree_neighbours.glsl.
#include "shared/brick.h"

#define SVO_LATTICE_POINTS 343  // 7^3

// Brick origins (texels) of child cells -1..2 per axis, index (x + 1) + 4 (y + 1) + 16 (z + 1);
// x < 0 for no brick. Set by loadLattice().
ivec3 cellOrigin[64];

int cellIndex(ivec3 c) { return (c.x + 1) + 4 * (c.y + 1) + 16 * (c.z + 1); }

void loadLattice(uint node, uint level) {
  for (int i = 0; i < 64; ++i) cellOrigin[i] = ivec3(-1);
  uint around[27];
  gatherNeighbourhood(node, level, around);
  for (int n = 0; n < 27; ++n) {
    ivec3 delta = ivec3(n % 3, (n / 3) % 3, n / 9) - 1;
    uint m = around[n];
    if (m == SVO_NO_NEIGHBOUR) continue;
    uint word = nodes[m].child;
    if ((word & SVO_NODE_SUBDIVIDE) == 0u) continue;
    uint tile = word & SVO_NODE_CHILD_MASK;
    for (uint c = 0u; c < 8u; ++c) {
      ivec3 cell = 2 * delta + ivec3(c & 1u, (c >> 1) & 1u, (c >> 2) & 1u);
      if (any(lessThan(cell, ivec3(-1))) || any(greaterThan(cell, ivec3(2)))) continue;
      uint child = tile * 8u + c;
      if (hasBrick(child)) cellOrigin[cellIndex(cell)] = ivec3(svoUnpackBrick(nodes[child].brick) * SVO_BRICK_SIZE);
    }
  }
}

// Index of lattice point a (-1..5 per axis).
int latticeIndex(ivec3 a) { return (a.x + 1) + 7 * (a.y + 1) + 49 * (a.z + 1); }
ivec3 latticePoint(int i) { return ivec3(i % 7, (i / 7) % 7, i / 49) - 1; }

// Texel of lattice point a in the first cell holding it (in x, y, z order) that has a
// brick; (-1, -1, -1) if none does (empty: value 0).
ivec3 latticeTexel(ivec3 a) {
  ivec3 lo = (a - 1) >> 1;
  ivec3 hi = a >> 1;
  for (int cz = lo.z; cz <= hi.z; ++cz) {
    for (int cy = lo.y; cy <= hi.y; ++cy) {
      for (int cx = lo.x; cx <= hi.x; ++cx) {
        ivec3 origin = cellOrigin[cellIndex(ivec3(cx, cy, cz))];
        if (origin.x < 0) continue;
        return origin + a - 2 * ivec3(cx, cy, cz);
      }
    }
  }
  return ivec3(-1);
}

// The separable [1 2 1]/4 weight of offset d (-1..1).
float latticeWeight(int d) { return d == 0 ? 0.5 : 0.25; }
