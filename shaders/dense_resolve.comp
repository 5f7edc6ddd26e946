// Dense store, fill step 4: one thread per slot turns its accumulator into the voxel's mean
// (lib/brick_leaf.glsl, rounded as the octree's leaf write rounds) and writes it to level 0
// of the albedo, normal and emission textures, and bit 0 of the occupancy's level 0 where it
// has opacity.
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "lib/dense_slots.glsl"
#include "lib/brick_leaf.glsl"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(rgba8, binding = SVO_IMG_DENSE_ALBEDO) writeonly restrict uniform image3D albedoOut;
layout(rgba8, binding = SVO_IMG_DENSE_NORMAL) writeonly restrict uniform image3D normalOut;
layout(rgba16f, binding = SVO_IMG_DENSE_EMISSION) writeonly restrict uniform image3D emissionOut;
layout(r8ui, binding = SVO_IMG_DENSE_OCCUPANCY) writeonly restrict uniform uimage3D occupancyOut;

void main() {
  uint s = svoThreadIndex();
  if (s >= min(voxelCount, slotCapacity)) return;
  uvec3 p = svoUnpackPosition(voxels[s]);
  if (!insideGrid(p)) return;
  LeafValue v = leafMeanAt(s * SVO_ACCUMULATOR_WORDS);
  imageStore(albedoOut, ivec3(p), svoQuantizeUnorm8(v.albedo));
  imageStore(normalOut, ivec3(p), svoQuantizeUnorm8(v.normal));
  // The emission as the octree's leaf value rounds it (R11F_G11F_B10F), so that the two stores
  // hold the same voxels; alpha the opacity.
  imageStore(emissionOut, ivec3(p), vec4(svoQuantizeR11G11B10F(v.emission.rgb), v.emission.a));
  // Occupied where the voxel has opacity: one the surface only touches (coverage 0) is empty,
  // as the octree's exports and tracer see it.
  vec4 albedo = svoQuantizeUnorm8(v.albedo);
  imageStore(occupancyOut, ivec3(p), uvec4(albedo.a > 0.0 ? SVO_DENSE_OCCUPIED : 0u));
}
