// The brick pool (Crassin et al. 2011): one 3x3x3 brick of voxel samples per non-empty node,
// samples at the node's corners, edge and face midpoints and centre, so that hardware
// trilinear filtering inside a node needs no neighbour. Bricks are laid out in a grid of
// `brickGrid` bricks inside 3D textures of 3 * brickGrid texels. The node's brick word packs
// the brick's grid coordinates 10:10:10.
//
// Values are opacity-premultiplied: albedo.rgb * opacity, opacity; empty space is 0.
#ifndef SVO_BRICK_H
#define SVO_BRICK_H
#include "shared/common.h"

#define SVO_BRICK_SIZE 3u
// Per-brick accumulator of the leaf write: fixed-point sums, order independent.
//   [0..2] albedo rgb in 1/255 units, [3] opacity in 1/255, [4..6] normal xyz in 1/127,
//   [7..9] emission rgb in 1/SVO_EMISSION_SCALE, [10] fragment count, [11] the leaf's packed position,
//   [12] count of the emitting fragments (emission > 0). The leaf's emission is the mean over its
//   emitting fragments only: a lamp lying on a ceiling shares its voxels with the ceiling's
//   fragments, and the lamp (in front) is what the voxel shows; a mean over all fragments
//   halved its emission (docs/octree.md, "Leaf values").
#define SVO_ACCUMULATOR_WORDS 13u
#define SVO_EMISSION_SCALE 64.0f

SVO_NAMESPACE_BEGIN

SVO_INLINE uint svoPackBrick(uvec3 b) { return (b.x & 1023u) | ((b.y & 1023u) << 10u) | ((b.z & 1023u) << 20u); }
SVO_INLINE uvec3 svoUnpackBrick(uint w) { return uvec3(w & 1023u, (w >> 10u) & 1023u, (w >> 20u) & 1023u); }

// Brick number b in a grid of g bricks, x fastest.
SVO_INLINE uvec3 svoBrickCoord(uint b, uvec3 g) { return uvec3(b % g.x, (b / g.x) % g.y, b / (g.x * g.y)); }
SVO_INLINE uint svoBrickIndex(uvec3 c, uvec3 g) { return c.x + g.x * (c.y + g.y * c.z); }

// Rounds to the nearest RGBA8 value before an image store: GL lets the store's own
// float-to-unorm conversion truncate (llvmpipe does), which would bias every level down.
SVO_INLINE vec4 svoQuantizeUnorm8(vec4 v) {
  return floor(clamp(v, vec4(0.0f), vec4(1.0f)) * 255.0f + vec4(0.5f)) / 255.0f;
}

SVO_NAMESPACE_END

#endif
