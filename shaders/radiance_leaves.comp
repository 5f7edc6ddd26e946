// Radiance, leaf level, in one pass: one thread per leaf writes all 27 samples of its brick
// in the leaf colour texture (a colour per sample: radiance per opacity, below). A voxel's own radiance is its mean emission plus the light
// injection's irradiance (light_injection_resolve.comp) and a bounce's gathered irradiance
// (radiance_bounce.comp, 0 without one) reflected by its mean albedo (Lambert, albedo / pi),
// both opacity-premultiplied like the brick pool; its own means and opacity are its leaf value
// (lib/leaf_values.glsl). The thread computes it for the 4x4x4 voxels around its leaf (its own
// 8 and its neighbours'; no pass writes those inputs), then applies the border transfer's rule
// (border_transfer.comp) to the 2x2x2 voxels around each sample's point, per direction d of
// travel along an axis: each of the four columns of two voxels along the axis composes front
// to back (the cone meets the voxel it comes from first, then what the other shows beyond it,
// shared/slab.h), and the sample is the mean over the four columns. Every leaf sharing a point
// computes it from the same voxels in the same order, so the duplicates are equal, and each
// thread writes only its own brick: no ownership, no read-back of the radiance textures, no
// second copy of the bricks.
#include "shared/bindings.h"
#include "lib/work_nodes.glsl"
#include "lib/octree_neighbours.glsl"
#include "lib/border_share.glsl"
#include "shared/radiance.h"
#include "shared/slab.h"

#include "shared/dispatch.h"
layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = SVO_BIND_INJECTION) readonly restrict buffer Injection {
  uint injection[];
};
// The leaves' colour texture (RadiancePool::leafColour): the pool's texel coordinates less
// its first layer's.
layout(r11f_g11f_b10f, binding = SVO_IMG_RADIANCE_LEAF) writeonly restrict uniform image3D leafColourImage;
uniform int leafLayerTexel0;
#include "lib/leaf_values.glsl"

uniform uvec3 brickGrid;
uniform uint level;

const float kPi = 3.14159265358979;

// The own radiance of voxel `voxel` (its leaf-value index; -1: empty) and its opacity.
vec4 voxelRadiance(int voxel) {
  if (voxel < 0) return vec4(0.0);
  OwnValue own = loadLeafValue(uint(voxel));
  uint base = uint(voxel) * SVO_INJECTION_WORDS;
  // The lights' irradiance, and what a bounce gathered (0 without one: radiance_bounce.comp).
  vec3 irradiance = vec3(uintBitsToFloat(injection[base]), uintBitsToFloat(injection[base + 1u]),
                         uintBitsToFloat(injection[base + 2u])) +
                    vec3(uintBitsToFloat(injection[base + 3u]), uintBitsToFloat(injection[base + 4u]),
                         uintBitsToFloat(injection[base + 5u]));
  // Both are premultiplied by the opacity already.
  return vec4(own.emission.rgb + own.albedo.rgb / kPi * irradiance, own.albedo.a);
}

void main() {
  uint node;
  if (!workNode(node)) return;
  if ((nodes[node].child & SVO_NODE_LEAF) == 0u) return;
  ivec3 origin = ivec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE);
  ivec3 around[27];
  gatherAround(node, level, around);
  // Own radiance (rgb) and opacity (a) of the 4x4x4 voxels around the leaf; 0 where empty.
  vec4 c[64];
  for (int i = 0; i < 64; ++i) {
    c[i] = voxelRadiance(voxelAround(around, ivec3(i % 4, (i / 4) % 4, i / 16) - 1, brickGrid));
  }
  // Per direction d along `axis`, with u and v the other two axes: each column of two voxels
  // along the axis composed once (col[]: the column from voxel a - 1 to a, a = 0..2, at each of
  // the 4 x 4 places (u, v) = -1..2; colA[] its opacity, shared/slab.h), then each sample's
  // value in that direction the mean of the four columns through its point, summed in the
  // order of lib/border_share's groups (u, then v, lower first), the same in every brick
  // holding the point. A sample keeps one colour: the sum of its six directions' radiance over
  // the sum of their opacities, its radiance per opacity; a reader multiplies it by the
  // direction's opacity (the opacity brick's, which the border transfer composes alike).
  vec3 col[48];
  float colA[48];
  vec3 radiance[27];
  float opacity[27];
  for (int s = 0; s < 27; ++s) {
    radiance[s] = vec3(0.0);
    opacity[s] = 0.0;
  }
  for (int d = 0; d < 6; ++d) {
    int axis = d / 2;
    bool negative = (d & 1) != 0;
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int k = 0; k < 48; ++k) {
      int a = k % 3, ru = (k / 3) % 4 - 1, rv = k / 12 - 1;
      ivec3 r = ivec3(0);
      r[axis] = a - 1;
      r[u] = ru;
      r[v] = rv;
      vec4 lo = c[around64(r)];
      r[axis] = a;
      vec4 hi = c[around64(r)];
      // + travels from the lower voxel into the upper one.
      col[k] = negative ? svoSlabRadiance(hi.rgb, hi.a, lo.rgb, lo.a) : svoSlabRadiance(lo.rgb, lo.a, hi.rgb, hi.a);
      colA[k] = svoSlabOpacity(lo.a, hi.a);
    }
    for (int s = 0; s < 27; ++s) {
      ivec3 p = ivec3(s % 3, (s / 3) % 3, s / 9);
      // The lower of the two columns across u is at p[u] - 1, across v at p[v] - 1.
      int base = p[axis] + 3 * p[u] + 12 * p[v];
      // g order of the 2x2x2 group without the axis bit: the lower axis of u and v first.
      bool uFirst = u < v;
      int second = uFirst ? 3 : 12, third = uFirst ? 12 : 3;
      radiance[s] += ((col[base] + col[base + second]) + col[base + third]) + col[base + 15];
      opacity[s] += ((colA[base] + colA[base + second]) + colA[base + third]) + colA[base + 15];
    }
  }
  for (int s = 0; s < 27; ++s) {
    // Premultiplied by the sample's isotropic opacity (the mean of its 8 voxels'), so that
    // trilinear filtering between a surface's point and empty space's keeps its radiance per
    // opacity, as the six premultiplied directions did.
    ivec3 p = ivec3(s % 3, (s / 3) % 3, s / 9);
    float iso = 0.0;
    for (int g = 0; g < 8; ++g) iso += c[around64(p - 1 + ivec3(g & 1, (g >> 1) & 1, (g >> 2) & 1))].a;
    vec3 colour = opacity[s] > 0.0 ? radiance[s] / opacity[s] : vec3(0.0);
    imageStore(leafColourImage, origin + p - ivec3(0, 0, leafLayerTexel0), vec4(colour * (iso * 0.125), 0.0));
  }
}
