// Border transfer of the leaves, in two steps (BorderTransfer), one thread per leaf with a
// brick in each (a leaf holds 2x2x2 voxels, shared/brick.h):
//   1. SVO_BORDER_CENTRES: each of the leaf's 8 voxels' own values, its accumulator's exact
//      mean (lib/brick_leaf.glsl) rounded as the RGBA8 / R11G11B10F texels round it, into the
//      leaf values buffer (lib/leaf_values.glsl), which the octree keeps after its build;
//   2. (default) every sample of the brick: a sample lies on a corner of voxels, and holds the
//      composition of the 2x2x2 voxels around it (in this leaf and its neighbours; voxels of
//      leaves without a brick and voxels without fragments counting as empty, 0), as a parent
//      sample of the mipmap holds its children's:
//   - albedo, normal, emission and the isotropic opacity: the mean over the 8 voxels;
//   - directional opacity along an axis: the sample's slab, one voxel on each side of the
//     point, so each of the four columns of two voxels along the axis composes (shared/slab.h:
//     the covers overlap, max), and the mean over the four columns.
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
  uint brick = brickNumber(nodes[node].brick);
  for (uint slot = 0u; slot < SVO_VOXELS_PER_LEAF; ++slot) {
    uint voxel = voxelIndex(brick, slot);
    if (voxel == SVO_NO_VOXEL) continue;  // an empty voxel of a static build has no slot
    LeafValue v = leafMean(nodes[node].brick, slot);
    storeLeafValue(voxel, v.albedo, v.normal, v.emission.rgb);
  }
}
#else
void main() {
  uint node;
  if (!workNode(node)) return;
  if (!hasBrick(node)) return;
  ivec3 origin = ivec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE);
  ivec3 around[27];
  gatherAround(node, level, around);
  // The own values of the 4x4x4 voxels around the leaf (its 8 and the 56 of its neighbours
  // that touch its brick's points); 0 where a leaf has no brick or a voxel no fragment.
  OwnValue own[64];
  for (int i = 0; i < 64; ++i) {
    int voxel = voxelAround(around, ivec3(i % 4, (i / 4) % 4, i / 16) - 1, brickGrid);
    own[i] = voxel < 0 ? emptyValue() : loadLeafValue(uint(voxel));
  }
  for (int s = 0; s < 27; ++s) {
    ivec3 p = ivec3(s % 3, (s / 3) % 3, s / 9);
    // The 2x2x2 voxels around the point, g = x | y << 1 | z << 2 from the lower one; summed in
    // this order by every brick holding the point, so the duplicates are equal.
    vec4 albedo = vec4(0.0), normal = vec4(0.0), emission = vec4(0.0), opacity = vec4(0.0);
    vec4 cover[8];
    for (int g = 0; g < 8; ++g) {
      OwnValue m = own[around64(p - 1 + ivec3(g & 1, (g >> 1) & 1, (g >> 2) & 1))];
      cover[g] = m.opacity;
      albedo += m.albedo;
      normal += m.normal;
      emission += m.emission;
      opacity += m.opacity;
    }
    const float w = 1.0 / 8.0;
    vec4 result = opacity * w;
    for (int axis = 0; axis < 3; ++axis) {
      int bit = 1 << axis;
      float sum = 0.0;
      for (int g = 0; g < 8; ++g) {
        if ((g & bit) != 0) continue;
        sum += svoSlabOpacity(cover[g][axis], cover[g | bit][axis]);
      }
      result[axis] = sum * 0.25;  // the mean over the four columns along the axis
    }
    ivec3 t = origin + p;
#ifdef SVO_BRICK_ATTRIBUTES
    imageStore(albedoPool, t, svoQuantizeUnorm8(albedo * w));
    imageStore(normalPool, t, svoQuantizeUnorm8(normal * w));
    imageStore(emissionPool, t, vec4(svoQuantizeR11G11B10F(emission.rgb * w), 1.0));
#endif
    imageStore(opacityPool, t, svoQuantizeUnorm8(result));
  }
}
#endif
