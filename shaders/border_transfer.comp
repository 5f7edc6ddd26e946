// Border transfer of the leaves, in two steps (BorderTransfer), one thread per leaf with a
// brick in each:
//   1. SVO_BORDER_CENTRES: the leaf's own values, its accumulator's exact mean (lib/
//      brick_leaf.glsl) rounded as the RGBA8 / R11G11B10F texel rounds it, into its brick's
//      centre sample, which is final: a group of one;
//   2. (default) every boundary sample, which the bricks of neighbouring leaves duplicate, set
//      from the centres of the leaves sharing that point (2 on a face, 4 on an edge, 8 at a
//      corner), leaves without a brick counting as empty (0):
//   - albedo, normal, emission and the isotropic opacity: the mean over the sharing leaves;
//   - directional opacity along an axis on which the point lies on a face: the sample's slab
//     straddles the face, half in the voxel on each side, so the two halves compose along
//     the axis (shared/slab.h: the covers overlap, max), averaged over the pairs across the
//     other shared axes; along an axis parallel to the face: the mean (a coverage).
// The sharing leaves are found along the neighbour pointers and summed in one fixed order,
// so every duplicate gets exactly the same value. Step 2 reads only centre samples, which it
// never writes, so the pool needs no second (staging) set of textures; and each leaf's mean is
// computed once, not once for each of the 27 bricks that read it.
#include "shared/bindings.h"
#include "lib/work_nodes.glsl"
#include "lib/octree_neighbours.glsl"
#include "lib/border_share.glsl"
#include "lib/brick_leaf.glsl"
#include "shared/slab.h"

#include "shared/dispatch.h"
layout(local_size_x = SVO_GROUP_SIZE) in;

// Step 2 reads the centre samples that step 1 wrote and writes the others.
layout(rgba8, binding = SVO_IMG_BRICK_ALBEDO) restrict uniform image3D albedoPool;
layout(rgba8, binding = SVO_IMG_BRICK_NORMAL) restrict uniform image3D normalPool;
layout(r11f_g11f_b10f, binding = SVO_IMG_BRICK_EMISSION) restrict uniform image3D emissionPool;
layout(rgba8, binding = SVO_IMG_BRICK_OPACITY) restrict uniform image3D opacityPool;

uniform uint level;

// A leaf's own values as its brick would hold them before the transfer.
struct OwnValue {
  vec4 albedo;
  vec4 normal;
  vec4 emission;  // rgb only: the emission texture has no alpha (the opacity is albedo.a)
  vec4 opacity;
};

#ifdef SVO_BORDER_CENTRES
void main() {
  uint node;
  if (!workNode(node)) return;
  if (!hasBrick(node)) return;
  LeafValue v = leafMean(nodes[node].brick);
  ivec3 centre = ivec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE) + 1;
  imageStore(albedoPool, centre, svoQuantizeUnorm8(v.albedo));
  imageStore(normalPool, centre, svoQuantizeUnorm8(v.normal));
  imageStore(emissionPool, centre, vec4(svoQuantizeR11G11B10F(v.emission.rgb), 1.0));
  imageStore(opacityPool, centre, svoQuantizeUnorm8(vec4(v.albedo.a)));
}
#else
// The own values of the leaf whose brick starts at texel `origin`: its centre sample (step 1);
// 0 without a brick.
OwnValue ownValue(ivec3 origin) {
  OwnValue o;
  if (origin.x < 0) {
    o.albedo = vec4(0.0);
    o.normal = vec4(0.0);
    o.emission = vec4(0.0);
    o.opacity = vec4(0.0);
    return o;
  }
  // Rounded again: a driver's unorm-to-float conversion need not give the float that
  // svoQuantizeUnorm8 computes for the same value (k / 255 in the last bit), and the sums
  // below must be those of the CPU reference.
  ivec3 centre = origin + 1;
  o.albedo = svoQuantizeUnorm8(imageLoad(albedoPool, centre));
  o.normal = svoQuantizeUnorm8(imageLoad(normalPool, centre));
  o.emission = imageLoad(emissionPool, centre);
  o.opacity = svoQuantizeUnorm8(imageLoad(opacityPool, centre));
  return o;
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
    if (s == 13) continue;  // the centre: step 1's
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
    imageStore(albedoPool, t, svoQuantizeUnorm8(albedo * w));
    imageStore(normalPool, t, svoQuantizeUnorm8(normal * w));
    imageStore(emissionPool, t, vec4(svoQuantizeR11G11B10F(emission.rgb * w), 1.0));
    imageStore(opacityPool, t, svoQuantizeUnorm8(result));
  }
}
#endif
