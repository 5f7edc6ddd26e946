// The leaf values buffer (shared/brick.h, SVO_LEAF_VALUE_WORDS): each leaf voxel's own value,
// rounded as its brick textures would hold it, by voxel index (lib/voxel_map.glsl: the
// occupied voxels only, or 8 per brick). The border transfer writes it
// from the leaf write's accumulators; the border transfer's second step, the radiance passes
// and the attribute bricks read it.
#include "shared/bindings.h"
#include "shared/brick.h"
#include "lib/voxel_map.glsl"

#ifndef SVO_LEAF_VALUES_ACCESS
#define SVO_LEAF_VALUES_ACCESS readonly
#endif
layout(std430, binding = SVO_BIND_LEAF_VALUES) SVO_LEAF_VALUES_ACCESS restrict buffer LeafValues {
  uint leafValues[];
};

// A voxel's own values, opacity-premultiplied (the brick pool's convention).
struct OwnValue {
  vec4 albedo;    // albedo rgb * opacity, opacity
  vec4 normal;    // (normal * 0.5 + 0.5) * opacity, opacity
  vec4 emission;  // emitted radiance rgb * opacity, 0 (the opacity is albedo's alpha)
  vec4 opacity;   // the isotropic opacity in every channel, as the opacity texture holds it
};

OwnValue emptyValue() {
  OwnValue o;
  o.albedo = vec4(0.0);
  o.normal = vec4(0.0);
  o.emission = vec4(0.0);
  o.opacity = vec4(0.0);
  return o;
}

OwnValue loadLeafValue(uint voxel) {
  uint base = voxel * SVO_LEAF_VALUE_WORDS;
  OwnValue o;
  // Rounded again: a driver may compute k / 255 otherwise than svoQuantizeUnorm8 does (in the
  // last bit), and the border transfer's sums must be the CPU reference's.
  o.albedo = svoQuantizeUnorm8(unpackUnorm4x8(leafValues[base]));
  o.normal = svoQuantizeUnorm8(unpackUnorm4x8(leafValues[base + 1u]));
  o.emission = vec4(svoUnpackR11G11B10F(leafValues[base + 2u]), 0.0);
  o.opacity = vec4(o.albedo.a);
  return o;
}

#ifdef SVO_LEAF_VALUES_WRITE
// Rounds each value as its texture's texel would (svoQuantizeUnorm8, svoQuantizeR11G11B10F),
// so the stored words are exact and every reader sees the values the CPU reference computes.
void storeLeafValue(uint voxel, vec4 albedo, vec4 normal, vec3 emission) {
  uint base = voxel * SVO_LEAF_VALUE_WORDS;
  vec3 e = svoQuantizeR11G11B10F(emission);
  leafValues[base] = packUnorm4x8(svoQuantizeUnorm8(albedo));
  leafValues[base + 1u] = packUnorm4x8(svoQuantizeUnorm8(normal));
  leafValues[base + 2u] = svoPackR11G11B10F(e);
}
#endif

// The voxel index (loadLeafValue) of voxel r (-1..2 per axis, relative to the leaf's first
// voxel) in the 4x4x4 voxels around a leaf, from the brick origins of the 27 leaves around it
// (gatherAround's order) in a brick grid of `grid` bricks; -1 where that leaf has no brick or
// the voxel no slot (the voxel is empty).
int voxelAround(ivec3 around[27], ivec3 r, uvec3 grid) {
  ivec3 leaf = (r + 2) / 2 - 1;  // -1, 0, 0, 1 for r = -1, 0, 1, 2
  ivec3 origin = around[(leaf.x + 1) + 3 * (leaf.y + 1) + 9 * (leaf.z + 1)];
  if (origin.x < 0) return -1;
  uint index = voxelIndex(svoBrickIndex(uvec3(origin) / SVO_BRICK_SIZE, grid), svoVoxelSlot(uvec3(r + 2)));
  return index == SVO_NO_VOXEL ? -1 : int(index);
}
// Index of voxel r (-1..2 per axis) in arrays of the 64 voxels around a leaf.
int around64(ivec3 r) { return (r.x + 1) + 4 * (r.y + 1) + 16 * (r.z + 1); }
