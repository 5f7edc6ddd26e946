// Radiance border transfer of the leaves, in place: every point that the bricks of
// neighbouring leaves duplicate gets its value from the leaves sharing it (leaves without a
// brick are empty), per direction d of travel (the brick transfer's rule, border_transfer.comp):
//   - along an axis parallel to the face the point lies on: the mean over the sharing leaves;
//   - along the axis across a face: the sample's slab is half in each voxel, so the cone
//     meets the voxel it comes from first, then what the other shows beyond it (shared/
//     slab.h), with each leaf's own opacity (its brick's centre sample); averaged over the
//     pairs across the other shared axes.
// So the face between a lit and an unlit voxel shows each side's own radiance to the cone
// that comes from that side. Each shared point is handled by one thread only, that of the
// first member of its sharing group (in the group's fixed order) with a brick: it reads
// every duplicate (each leaf's own value, written by radiance_resolve.comp), then writes the
// result to every duplicate. No other thread touches those texels: no staging copy.
#include "lib/work_nodes.glsl"
#include "lib/octree_neighbours.glsl"
#include "lib/border_share.glsl"
#include "shared/slab.h"

layout(local_size_x = 64) in;

#include "lib/radiance_images.glsl"
layout(binding = 6) uniform sampler3D opacityPool;

uniform uint level;

void main() {
  uint node;
  if (!workNode(node)) return;
  if (!hasBrick(node)) return;
  ivec3 origin = ivec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE);
  ivec3 around[27];
  gatherAround(node, level, around);
  for (int s = 0; s < 27; ++s) {
    if (s == 13) continue;  // the centre is nobody else's
    ivec3 texels[8];
    ivec3 span;
    int members = sharingGroup(s, around, texels, span);
    int owner = 0;
    while (owner < 7 && texels[owner].x < 0) ++owner;
    if (texels[owner] != origin + ivec3(s % 3, (s / 3) % 3, s / 9)) continue;
    vec3 alpha[8];
    for (int g = 0; g < 8; ++g) {
      alpha[g] = texels[g].x < 0 ? vec3(0.0)
                                 : texelFetch(opacityPool, memberCentre(texels[g], s, g, span), 0).xyz;
    }
    float w = 1.0 / float(members);
    vec3 result[6];
    for (int d = 0; d < 6; ++d) {
      vec3 c[8];
      for (int g = 0; g < 8; ++g) c[g] = texels[g].x < 0 ? vec3(0.0) : loadRadiance(d, texels[g]);
      int axis = d / 2;
      vec3 sum = vec3(0.0);
      if (span[axis] == 0) {
        for (int g = 0; g < 8; ++g) sum += c[g];
        result[d] = sum * w;
        continue;
      }
      int bit = 1 << axis;
      bool negative = (d & 1) != 0;
      for (int g = 0; g < 8; ++g) {
        if ((g & bit) != 0 || any(greaterThan(ivec3(g & 1, (g >> 1) & 1, (g >> 2) & 1), span))) continue;
        int lo = g, hi = g | bit;  // + travels from the lower voxel into the upper one
        sum += negative ? svoSlabRadiance(c[hi], alpha[hi][axis], c[lo], alpha[lo][axis])
                        : svoSlabRadiance(c[lo], alpha[lo][axis], c[hi], alpha[hi][axis]);
      }
      result[d] = sum * 2.0 * w;
    }
    for (int d = 0; d < 6; ++d) {
      for (int g = 0; g < 8; ++g) {
        if (texels[g].x >= 0) storeRadiance(d, texels[g], result[d]);
      }
    }
  }
}
