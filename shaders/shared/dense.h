// The dense store (the seed thesis's baseline, Dinse 2015; docs/dense.md), shared by C++ and
// GLSL. Everything sits on the N^3 grid of the octree's leaves (N = 2^D, docs/resolution.md):
// texel (i, j, k) of level 0 is leaf voxel (i, j, k); mip level k has (N >> k)^3 texels, and
// level k corresponds to octree level D - k.
//
//  - index (R32UI, level 0): 0 for an empty voxel, else 1 + the voxel's slot;
//  - voxels (buffer): the packed position of each slot (the occupied voxels, in the order the
//    marking pass found them);
//  - accumulators (buffer): SVO_ACCUMULATOR_WORDS ints per slot, the octree leaf write's
//    fixed-point sums (shaders/shared/brick.h), so both stores start from identical means;
//  - injection (buffer): SVO_INJECTION_WORDS per slot, light injection's sums
//    (shaders/shared/radiance.h);
//  - albedo (RGBA8), normal (RGBA8), emission (RGBA16F), level 0: the voxel means,
//    opacity-premultiplied as the brick pool stores them; the opacity is albedo.a;
//  - six radiance textures (RGBA16F, full mip chains), X+, X-, Y+, Y-, Z+, Z-: rgb the
//    opacity-premultiplied radiance seen by a cone travelling that way, a the directional
//    opacity along the axis (seed thesis eq. 3.1 and 3.2);
//  - occupancy (R8UI, full mip chain): bit 0 set where the texel's cell holds a voxel, bit 1
//    where the cell or one of its 26 neighbours of the same level does (empty-space skipping).
#ifndef SVO_DENSE_H
#define SVO_DENSE_H
#include "shared/common.h"

#define SVO_DENSE_OCCUPIED 1u
#define SVO_DENSE_NEAR 2u
// Bytes per texel of each texture, and per slot of each buffer.
#define SVO_DENSE_RADIANCE_BYTES 8u
#define SVO_DENSE_OCCUPANCY_BYTES 1u
#define SVO_DENSE_ALBEDO_BYTES 4u
#define SVO_DENSE_NORMAL_BYTES 4u
#define SVO_DENSE_EMISSION_BYTES 8u
#define SVO_DENSE_INDEX_BYTES 4u

#endif
