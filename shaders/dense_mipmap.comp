// Dense store, the directional mipmap, one level (src/dense/DenseRadiance.h): one thread per
// texel of `level` pre-integrates its 2x2x2 children of level - 1 for each of the six
// directions, as the seed thesis does and with the octree mipmap's definitions
// (radiance_mipmap.comp, mipmap.comp): along the direction's axis the two children of each
// row are composed front to back in the direction of travel, colour by eq. 3.1
// (premultiplied: c' = c1 + (1 - a1) c2) and opacity by eq. 3.2 (a' = a1 + (1 - a1) a2), with
// the children's directional opacity of that axis; the four rows across the axis are then
// averaged. The octree's lattice has a sample between the children and a [1 2 1]/4 Gaussian
// across rows; the dense grid has only the children (docs/dense.md).
#include "shared/bindings.h"
#include "lib/dense_images.glsl"

#include "shared/dispatch.h"
layout(local_size_x = SVO_VOLUME_TILE, local_size_y = SVO_VOLUME_TILE, local_size_z = SVO_VOLUME_TILE) in;

layout(binding = SVO_TEX_RADIANCE_XP) uniform sampler3D inXp;
layout(binding = SVO_TEX_RADIANCE_XN) uniform sampler3D inXn;
layout(binding = SVO_TEX_RADIANCE_YP) uniform sampler3D inYp;
layout(binding = SVO_TEX_RADIANCE_YN) uniform sampler3D inYn;
layout(binding = SVO_TEX_RADIANCE_ZP) uniform sampler3D inZp;
layout(binding = SVO_TEX_RADIANCE_ZN) uniform sampler3D inZn;

uniform int level;  // 1..D, written; level - 1 is read
uniform int size;   // texels per axis of `level`

vec4 fetchDense(int d, ivec3 t) {
  int lod = level - 1;
  return d == 0   ? texelFetch(inXp, t, lod)
         : d == 1 ? texelFetch(inXn, t, lod)
         : d == 2 ? texelFetch(inYp, t, lod)
         : d == 3 ? texelFetch(inYn, t, lod)
         : d == 4 ? texelFetch(inZp, t, lod)
                  : texelFetch(inZn, t, lod);
}

void main() {
  ivec3 t = ivec3(gl_GlobalInvocationID);
  if (any(greaterThanEqual(t, ivec3(size)))) return;
  for (int d = 0; d < 6; ++d) {
    int axis = d / 2;
    bool negative = (d & 1) != 0;
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    vec4 sum = vec4(0.0);
    for (int r = 0; r < 4; ++r) {
      ivec3 lo = 2 * t;
      lo[u] += r & 1;
      lo[v] += r >> 1;
      ivec3 hi = lo;
      hi[axis] += 1;
      vec4 c0 = fetchDense(d, lo), c1 = fetchDense(d, hi);
      // Front to back along the direction of travel: + meets the lower child first.
      vec4 front = negative ? c1 : c0, back = negative ? c0 : c1;
      sum += vec4(front.rgb + (1.0 - front.a) * back.rgb, front.a + (1.0 - front.a) * back.a);
    }
    storeDense(d, t, 0.25 * sum);
  }
}
