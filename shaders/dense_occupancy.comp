// Dense store, the occupancy pyramid (empty-space skipping): one thread per texel of `level`.
// reduce: bit 0 = any of the 8 children (level - 1) has bit 0. near: bit 1 = bit 0 of the
// texel or of any of its 26 neighbours of the same level, so that a texel without bit 1 lies
// where every trilinear sample of this level or finer reads 0 (src/dense/DenseStore.h).
// The near step reads and writes the same level; it changes bit 1 only, and reads bit 0 only.
#include "shared/bindings.h"
#include "shared/dense.h"

#include "shared/dispatch.h"
layout(local_size_x = SVO_VOLUME_TILE, local_size_y = SVO_VOLUME_TILE, local_size_z = SVO_VOLUME_TILE) in;

layout(binding = SVO_TEX_OCCUPANCY_PYRAMID) uniform usampler3D occupancyIn;
layout(r8ui, binding = SVO_IMG_OCCUPANCY_PYRAMID) writeonly restrict uniform uimage3D occupancyOut;

uniform int level;
uniform int size;  // texels per axis of `level`
uniform int nearStep;  // 0: reduce from level - 1; 1: the near bit of `level`

void main() {
  ivec3 t = ivec3(gl_GlobalInvocationID);
  if (any(greaterThanEqual(t, ivec3(size)))) return;
  uint bits = 0u;
  if (nearStep == 0) {
    for (int c = 0; c < 8; ++c) {
      ivec3 child = 2 * t + ivec3(c & 1, (c >> 1) & 1, c >> 2);
      bits |= texelFetch(occupancyIn, child, level - 1).r & SVO_DENSE_OCCUPIED;
    }
  } else {
    bits = texelFetch(occupancyIn, t, level).r & SVO_DENSE_OCCUPIED;
    uint near = 0u;
    for (int n = 0; n < 27; ++n) {
      ivec3 q = t + ivec3(n % 3, (n / 3) % 3, n / 9) - 1;
      if (any(lessThan(q, ivec3(0))) || any(greaterThanEqual(q, ivec3(size)))) continue;
      near |= texelFetch(occupancyIn, q, level).r & SVO_DENSE_OCCUPIED;
    }
    if (near != 0u) bits |= SVO_DENSE_NEAR;
  }
  imageStore(occupancyOut, t, uvec4(bits));
}
