// Border transfer of the leaves, in two steps (BorderTransfer), one thread per leaf with a
// brick in each:
//   1. SVO_BORDER_CENTRES: the leaf's own values, its accumulator's exact mean (lib/
//      brick_leaf.glsl) rounded as the RGBA8 / R11G11B10F texels round it, into the leaf
//      values buffer (lib/leaf_values.glsl), which the octree keeps after its build;
//   2. (default) every sample of the brick, from the own values of the leaves sharing its
//      point (1 at the centre, 2 on a face, 4 on an edge, 8 at a corner), leaves without a
//      brick counting as empty (0):
//   - albedo, normal, emission and the isotropic opacity: the mean over the sharing leaves;
//   - directional opacity along an axis on which the point lies on a face: the sample's slab
//     straddles the face, half in the voxel on each side, so the two halves compose along
//     the axis (shared/slab.h: the covers overlap, max), averaged over the pairs across the
//     other shared axes; along an axis parallel to the face: the mean (a coverage).
//   The opacity brick is always written; albedo, normal and emission (SVO_BRICK_ATTRIBUTES)
//   only where the attribute bricks are asked for (OctreePipeline::attributes): no pass of a
//   frame reads them.
// The sharing leaves are found along the neighbour pointers and summed in one fixed order,
// so every duplicate gets exactly the same value. Step 2 reads only the leaf values, which it
// never writes, so the pool needs no second (staging) set of textures; and each leaf's mean is
// computed once, not once for each of the 27 bricks that read it.
#include "shared/bindings.h"
#include "lib/work_nodes.glsl"
#include "lib/octree_neighbours.glsl"
#include "lib/border_share.glsl"
#ifdef SVO_BORDER_CENTRES
#define SVO_LEAF_VALUES_ACCESS
#define SVO_LEAF_VALUES_WRITE 1
#include "lib/brick_leaf.glsl"
#else
uniform uvec3 brickGrid;
#endif
#include "lib/leaf_values.glsl"
#include "shared/slab.h"

#include "shared/dispatch.h"
layout(local_size_x = SVO_GROUP_SIZE) in;

#ifndef SVO_BORDER_CENTRES
#ifdef SVO_BRICK_ATTRIBUTES
layout(rgba8, binding = SVO_IMG_BRICK_ALBEDO) writeonly restrict uniform image3D albedoPool;
layout(rgba8, binding = SVO_IMG_BRICK_NORMAL) writeonly restrict uniform image3D normalPool;
layout(r11f_g11f_b10f, binding = SVO_IMG_BRICK_EMISSION) writeonly restrict uniform image3D emissionPool;
#endif
layout(rgba8, binding = SVO_IMG_BRICK_OPACITY) writeonly restrict uniform image3D opacityPool;
#endif

uniform uint level;

#ifdef SVO_BORDER_CENTRES
void main() {
  uint node;
  if (!workNode(node)) return;
  if (!hasBrick(node)) return;
  LeafValue v = leafMean(nodes[node].brick);
  storeLeafValue(brickNumber(nodes[node].brick), v.albedo, v.normal, v.emission.rgb);
}
#else
// The own values of the leaf whose brick starts at texel `origin`; 0 without a brick.
OwnValue ownValue(ivec3 origin) {
  if (origin.x < 0) return emptyValue();
  return loadLeafValue(svoBrickIndex(uvec3(origin) / SVO_BRICK_SIZE, brickGrid));
}

void main() {
  uint node;
  if (!workNode(node)) return;
  if (!hasBrick(node)) return;
  ivec3 origin = ivec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE);
  ivec3 around[27];
  gatherAround(node, level, around);
  OwnValue own[27];
  for (int n = 0; n < 27; ++n) own[n] = ownValue(around[n]);
  for (int s = 0; s < 27; ++s) {
    int member[8];
    ivec3 span;
    int members = sharingMembers(s, around, member, span);
    vec4 albedo = vec4(0.0), normal = vec4(0.0), emission = vec4(0.0), opacity = vec4(0.0);
    vec4 cover[8];
    for (int g = 0; g < 8; ++g) {
      if (member[g] < 0) {
        cover[g] = vec4(0.0);
        continue;
      }
      OwnValue m = own[member[g]];
      cover[g] = m.opacity;
      albedo += m.albedo;
      normal += m.normal;
      emission += m.emission;
      opacity += m.opacity;
    }
    float w = 1.0 / float(members);
    vec4 result = opacity * w;
    for (int axis = 0; axis < 3; ++axis) {
      if (span[axis] == 0) continue;
      int bit = 1 << axis;
      float sum = 0.0;
      for (int g = 0; g < 8; ++g) {
        if ((g & bit) != 0 || any(greaterThan(ivec3(g & 1, (g >> 1) & 1, (g >> 2) & 1), span))) continue;
        sum += svoSlabOpacity(cover[g][axis], cover[g | bit][axis]);
      }
      result[axis] = sum * 2.0 * w;
    }
    ivec3 t = origin + ivec3(s % 3, (s / 3) % 3, s / 9);
#ifdef SVO_BRICK_ATTRIBUTES
    imageStore(albedoPool, t, svoQuantizeUnorm8(albedo * w));
    imageStore(normalPool, t, svoQuantizeUnorm8(normal * w));
    imageStore(emissionPool, t, vec4(svoQuantizeR11G11B10F(emission.rgb * w), 1.0));
#endif
    imageStore(opacityPool, t, svoQuantizeUnorm8(result));
  }
}
#endif
