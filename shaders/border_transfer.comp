// Border transfer of the leaves. One thread per leaf with a brick reads the staged bricks
// (each leaf's own values at all 27 samples) and writes the final brick: its centre sample
// unchanged, and every boundary sample, which the bricks of neighbouring leaves duplicate,
// set from the leaves sharing that point (2 on a face, 4 on an edge, 8 at a corner), leaves
// without a brick counting as empty (0):
//   - albedo, normal, emission and the isotropic opacity: the mean over the sharing leaves;
//   - directional opacity along an axis on which the point lies on a face: the sample's slab
//     straddles the face, half in the voxel on each side, so the two halves compose along
//     the axis (shared/slab.h: the covers overlap, max), averaged over the pairs across the
//     other shared axes; along an axis parallel to the face: the mean (a coverage).
// The sharing leaves are found along the neighbour pointers and summed in one fixed order,
// so every duplicate gets exactly the same value. Interior levels need no transfer: their
// mipmap computes every sample, shared ones included, from the whole lattice (mipmap.comp).
#include "shared/bindings.h"
#include "lib/work_nodes.glsl"
#include "lib/octree_neighbours.glsl"
#include "lib/border_share.glsl"
#include "shared/slab.h"

#include "shared/dispatch.h"
layout(local_size_x = SVO_GROUP_SIZE) in;

layout(binding = SVO_TEX_VOXEL_ALBEDO) uniform sampler3D albedoStaged;
layout(binding = SVO_TEX_VOXEL_NORMAL) uniform sampler3D normalStaged;
layout(binding = SVO_TEX_VOXEL_EMISSION) uniform sampler3D emissionStaged;
layout(binding = SVO_TEX_VOXEL_OPACITY) uniform sampler3D opacityStaged;
layout(rgba8, binding = SVO_IMG_BRICK_ALBEDO) writeonly restrict uniform image3D albedoOut;
layout(rgba8, binding = SVO_IMG_BRICK_NORMAL) writeonly restrict uniform image3D normalOut;
layout(rgba16f, binding = SVO_IMG_BRICK_EMISSION) writeonly restrict uniform image3D emissionOut;
layout(rgba8, binding = SVO_IMG_BRICK_OPACITY) writeonly restrict uniform image3D opacityOut;

uniform uint level;

vec4 staged(sampler3D s, ivec3 t) { return t.x < 0 ? vec4(0.0) : texelFetch(s, t, 0); }

void main() {
  uint node;
  if (!workNode(node)) return;
  if (!hasBrick(node)) return;
  ivec3 origin = ivec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE);
  ivec3 around[27];
  gatherAround(node, level, around);
  for (int s = 0; s < 27; ++s) {
    ivec3 texels[8];
    ivec3 span;
    int members = sharingGroup(s, around, texels, span);
    vec4 albedo = vec4(0.0), normal = vec4(0.0), emission = vec4(0.0), opacity = vec4(0.0);
    vec4 own[8];
    for (int g = 0; g < 8; ++g) {
      own[g] = staged(opacityStaged, texels[g]);
      albedo += staged(albedoStaged, texels[g]);
      normal += staged(normalStaged, texels[g]);
      emission += staged(emissionStaged, texels[g]);
      opacity += own[g];
    }
    float w = 1.0 / float(members);
    vec4 result = opacity * w;
    for (int axis = 0; axis < 3; ++axis) {
      if (span[axis] == 0) continue;
      int bit = 1 << axis;
      float sum = 0.0;
      for (int g = 0; g < 8; ++g) {
        if ((g & bit) != 0 || any(greaterThan(ivec3(g & 1, (g >> 1) & 1, (g >> 2) & 1), span))) continue;
        sum += svoSlabOpacity(own[g][axis], own[g | bit][axis]);
      }
      result[axis] = sum * 2.0 * w;
    }
    ivec3 t = origin + ivec3(s % 3, (s / 3) % 3, s / 9);
    imageStore(albedoOut, t, svoQuantizeUnorm8(albedo * w));
    imageStore(normalOut, t, svoQuantizeUnorm8(normal * w));
    imageStore(emissionOut, t, emission * w);
    imageStore(opacityOut, t, svoQuantizeUnorm8(result));
  }
}
