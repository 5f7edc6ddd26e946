// Dense store, fill step 2: one thread per slot in [firstSlot, slotCount) writes 1 + its slot
// into the index image at its voxel (the marking step left a marker there). With clearSlots
// set it undoes a dynamic update's slots instead: index 0, and the voxel's values 0.
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "lib/dense_slots.glsl"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(r32ui, binding = SVO_IMG_DENSE_INDEX) writeonly restrict uniform uimage3D denseIndex;
layout(rgba8, binding = SVO_IMG_DENSE_ALBEDO) writeonly restrict uniform image3D albedoOut;
layout(rgba8, binding = SVO_IMG_DENSE_NORMAL) writeonly restrict uniform image3D normalOut;
layout(rgba16f, binding = SVO_IMG_DENSE_EMISSION) writeonly restrict uniform image3D emissionOut;

uniform uint firstSlot;
uniform uint slotCount;
uniform int clearSlots;

void main() {
  uint s = firstSlot + svoThreadIndex();
  if (s >= min(slotCount, slotCapacity)) return;
  uvec3 p = svoUnpackPosition(voxels[s]);
  if (!insideGrid(p)) return;
  if (clearSlots != 0) {
    imageStore(denseIndex, ivec3(p), uvec4(0u));
    imageStore(albedoOut, ivec3(p), vec4(0.0));
    imageStore(normalOut, ivec3(p), vec4(0.0));
    imageStore(emissionOut, ivec3(p), vec4(0.0));
  } else {
    imageStore(denseIndex, ivec3(p), uvec4(s + 1u));
  }
}
