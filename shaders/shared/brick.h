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
// A leaf holds 2x2x2 voxels (shared/octree.h); the leaf write's accumulators, the leaf values
// and the light injection's sums are per voxel: SVO_VOXELS_PER_LEAF per brick, voxel slot
// svoVoxelSlot. A leaf's brick samples sit at the voxels' corners (Crassin et al. 2011): sample
// (i, j, k) of the leaf at 2p (in voxels) is the point 2p + (i, j, k), shared by the 2x2x2
// voxels 2p + (i, j, k) - 1 + (0..1)^3, and holds their composition (border_transfer.comp).
#define SVO_VOXELS_PER_LEAF 8u
// Per-voxel accumulator of the leaf write: fixed-point sums, order independent.
//   [0..2] albedo rgb in 1/255 units times the fragment's coverage, [3] opacity (the
//   fragments' coverage, their albedo alpha) in 1/255, [4..6] normal xyz in 1/127 times the
//   coverage in 1/255, over 16, [7..9] emission rgb in 1/SVO_EMISSION_SCALE times the
//   coverage (each product rounded to an integer), [10] fragment count, [11] the leaf's
//   packed position, [12] the emitting fragments' (emission > 0) coverage in 1/255.
// The voxel's value ("coverage", docs/octree.md, "Leaf values"): albedo and normal are the
// coverage-weighted means over its fragments; opacity is their coverage summed, at most 1, so that a voxel a
// surface crosses is opaque and one it only touches (at an edge or a corner, which the
// conservative test keeps) is empty; the premultiplied emission is [7..9] over
// max([12], 1 voxel): over the emitters only (a lamp lying on a ceiling shares its voxels with
// the ceiling's fragments, and the lamp, in front, is what the voxel shows; a mean over all
// fragments halved it), and a voxel an emitter covers a quarter of emits a quarter of its
// radiance, so that the voxels emit the surface's flux (at full radiance in every voxel it
// touched, a two-voxel emitter gave three to four times its flux).
#define SVO_ACCUMULATOR_WORDS 13u
#define SVO_EMISSION_SCALE 64.0f
// Per-voxel leaf value (each of a leaf's 8 voxels, kept for the whole octree's life): what the
// radiance passes and the attribute bricks are made from once the build's accumulators are
// gone. Words: [0] albedo rgb * opacity, opacity (packUnorm4x8 of the RGBA8-rounded mean);
// [1] (normal * 0.5 + 0.5) * opacity, opacity (the same); [2] emission rgb * opacity, the
// GL_R11F_G11F_B10F bits of the rounded value (svoPackR11G11B10F: exact). An empty voxel of an
// octree with 8 slots per brick has 0 words (a static build's has no slot: the voxel map).
#define SVO_LEAF_VALUE_WORDS 3u

SVO_NAMESPACE_BEGIN

SVO_INLINE uint svoPackBrick(uvec3 b) { return (b.x & 1023u) | ((b.y & 1023u) << 10u) | ((b.z & 1023u) << 20u); }
SVO_INLINE uvec3 svoUnpackBrick(uint w) { return uvec3(w & 1023u, (w >> 10u) & 1023u, (w >> 20u) & 1023u); }

// Brick number b in a grid of g bricks, x fastest.
SVO_INLINE uvec3 svoBrickCoord(uint b, uvec3 g) { return uvec3(b % g.x, (b / g.x) % g.y, b / (g.x * g.y)); }
SVO_INLINE uint svoBrickIndex(uvec3 c, uvec3 g) { return c.x + g.x * (c.y + g.y * c.z); }
// The slot (0..7, x | y << 1 | z << 2) of voxel position v in its leaf.
SVO_INLINE uint svoVoxelSlot(uvec3 v) { return (v.x & 1u) | ((v.y & 1u) << 1u) | ((v.z & 1u) << 2u); }

// The voxel map (BrickPool::voxelMap): per brick, (base, mask). Bit s of the mask says that
// voxel slot s of the brick's leaf has values; its index in the leaf values and the injection
// sums is then base + the number of set bits below s. A static build keeps the occupied
// voxels only (the mask from the leaf write, the bases handed out in the pass
// voxel_map.comp); an octree that dynamic updates change keeps 8 per brick (base = brick * 8,
// mask 0xFF), so that a voxel filled later has its slot. SVO_NO_VOXEL: the voxel has none.
#define SVO_NO_VOXEL 0xFFFFFFFFu
#define SVO_VOXEL_MAP_WORDS 2u
SVO_INLINE uint svoVoxelIndex(uvec2 entry, uint slot) {
  return ((entry.y >> slot) & 1u) == 0u ? SVO_NO_VOXEL : entry.x + uint(bitCount(entry.y & ((1u << slot) - 1u)));
}

// Rounds to the nearest RGBA8 value before an image store: GL lets the store's own
// float-to-unorm conversion truncate (llvmpipe does), which would bias every level down.
SVO_INLINE vec4 svoQuantizeUnorm8(vec4 v) {
  return floor(clamp(v, vec4(0.0f), vec4(1.0f)) * 255.0f + vec4(0.5f)) / 255.0f;
}

// The nearest value of an unsigned float of `mantissaBits` explicit mantissa bits and 5
// exponent bits (the channels of GL_R11F_G11F_B10F: 6 bits for red and green, 5 for blue), at
// most `maxValue`; 0 for negative values and NaN. Quantizing before an image store makes the
// store exact, so the GPU and the CPU references round alike (GL leaves the conversion's
// rounding to the implementation).
SVO_INLINE float svoQuantizeUfloat(float x, uint mantissaBits, float maxValue) {
  if (!(x > 0.0f)) return 0.0f;
  x = min(x, maxValue);
  if (x < 6.103515625e-05f) {
    // Below the smallest normal value, 2^-14, the format's step is fixed: 2^-(14 + bits).
    float step = uintBitsToFloat((127u - 14u - mantissaBits) << 23u);
    return floor(x / step + 0.5f) * step;
  }
  uint drop = 23u - mantissaBits;
  uint bits = (floatBitsToUint(x) + (1u << (drop - 1u))) & ~((1u << drop) - 1u);
  return min(uintBitsToFloat(bits), maxValue);
}

// An RGB value as a GL_R11F_G11F_B10F texel holds it (the emission bricks; the radiance pool,
// the same format, still leaves its rounding to the image store).
SVO_INLINE vec3 svoQuantizeR11G11B10F(vec3 v) {
  return vec3(svoQuantizeUfloat(v.x, 6u, 65024.0f), svoQuantizeUfloat(v.y, 6u, 65024.0f),
              svoQuantizeUfloat(v.z, 5u, 64512.0f));
}

// The GL_R11F_G11F_B10F bits of v, which svoQuantizeR11G11B10F has rounded (so exact): a half
// float has the same 5 exponent bits and more mantissa bits, so each channel is its half's bits
// without the sign and the low 4 (red, green) or 5 (blue) mantissa bits, which are 0.
SVO_INLINE uint svoPackR11G11B10F(vec3 v) {
  uint r = (packHalf2x16(vec2(v.x, 0.0f)) >> 4u) & 0x7FFu;
  uint g = (packHalf2x16(vec2(v.y, 0.0f)) >> 4u) & 0x7FFu;
  uint b = (packHalf2x16(vec2(v.z, 0.0f)) >> 5u) & 0x3FFu;
  return r | (g << 11u) | (b << 22u);
}
SVO_INLINE vec3 svoUnpackR11G11B10F(uint w) {
  return vec3(unpackHalf2x16((w & 0x7FFu) << 4u).x, unpackHalf2x16(((w >> 11u) & 0x7FFu) << 4u).x,
              unpackHalf2x16(((w >> 22u) & 0x3FFu) << 5u).x);
}

SVO_NAMESPACE_END

#endif
