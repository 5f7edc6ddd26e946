// Dense store, fill step 1 (src/dense/DenseBuilder.h): one thread per voxel fragment marks its
// voxel in the index image; the first fragment of a voxel that was empty takes the next slot
// and records the voxel's position there. A slot past the capacity is counted, not written
// (the host reports the overflow); a fragment outside the grid is ignored.
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "lib/dense_slots.glsl"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = SVO_BIND_FRAGMENTS) readonly restrict buffer FragmentBuffer {
  VoxelFragment fragments[];
};
layout(r32ui, binding = SVO_IMG_DENSE_INDEX) restrict uniform uimage3D denseIndex;

uniform uint fragmentCount;

void main() {
  uint i = svoThreadIndex();
  if (i >= fragmentCount) return;
  uint word = fragments[i].position;
  uvec3 p = svoUnpackPosition(word);
  if (!insideGrid(p)) return;
  if (imageAtomicCompSwap(denseIndex, ivec3(p), 0u, 0xFFFFFFFFu) != 0u) return;
  uint slot = atomicAdd(voxelCount, 1u);
  if (slot < slotCapacity) voxels[slot] = word;
}
