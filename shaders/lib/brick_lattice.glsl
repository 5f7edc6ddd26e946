// The 5x5x5 lattice that a subdivided node's eight children's bricks form (mipmapping):
// lattice point a (0..4 per axis) lies in child 0 on an axis for 0..2 and in child 1 for
// 2..4 (point 2 is shared, with equal values after the children's border transfer). Needs
// lib/octree_neighbours.glsl for hasBrick.
#include "shared/brick.h"

// The children's brick origins in the pool, set by loadChildren(); x < 0 for no brick.
ivec3 childOrigin[8];

void loadChildren(uint childTile) {
  for (uint c = 0u; c < 8u; ++c) {
    uint child = childTile * 8u + c;
    childOrigin[c] = hasBrick(child) ? ivec3(svoUnpackBrick(nodes[child].brick) * SVO_BRICK_SIZE)
                                     : ivec3(-1);
  }
}

// Texel of lattice point a in the first child, in (x, y, z) order of the candidates, that
// has a brick; (-1, -1, -1) if none does (empty: value 0).
ivec3 latticeTexel(ivec3 a) {
  ivec3 lo = ivec3(greaterThanEqual(a, ivec3(3)));
  ivec3 hi = ivec3(greaterThanEqual(a, ivec3(2)));
  for (int cz = lo.z; cz <= hi.z; ++cz) {
    for (int cy = lo.y; cy <= hi.y; ++cy) {
      for (int cx = lo.x; cx <= hi.x; ++cx) {
        ivec3 origin = childOrigin[cx | (cy << 1) | (cz << 2)];
        if (origin.x < 0) continue;
        return origin + a - 2 * ivec3(cx, cy, cz);
      }
    }
  }
  return ivec3(-1);
}

bool insideLattice(ivec3 a) { return all(greaterThanEqual(a, ivec3(0))) && all(lessThanEqual(a, ivec3(4))); }

// The separable [1 2 1]/4 weight of offset d (-1..1).
float latticeWeight(int d) { return d == 0 ? 0.5 : 0.25; }
