// Radiance, leaf level, in one pass: one thread per leaf writes all 27 samples of its brick
// in the six direction textures, each from the own radiance of the leaves sharing the sample.
// A leaf's own radiance is its mean emission plus the light injection's irradiance
// (light_injection_resolve.comp) and a bounce's gathered irradiance (radiance_bounce.comp, 0
// without one) reflected by its mean albedo (Lambert, albedo / pi), both
// opacity-premultiplied like the brick pool; its own means are its leaf value (lib/
// leaf_values.glsl) and its opacity its opacity brick's centre sample.
// The thread computes it for itself and its 26 neighbours from those inputs (no pass writes
// them), then applies the border transfer's rule to each sample's sharing group
// (lib/border_share.glsl; the brick transfer's rule, border_transfer.comp), per direction d
// of travel:
//   - along an axis parallel to the face the point lies on: the mean over the sharing leaves;
//   - along the axis across a face: the sample's slab is half in each voxel, so the cone
//     meets the voxel it comes from first, then what the other shows beyond it (shared/
//     slab.h), with each leaf's own opacity (its brick's centre sample); averaged over the
//     pairs across the other shared axes.
// The centre is the leaf's own radiance (a group of one). So the face between a lit and an
// unlit voxel shows each side's own radiance to the cone that comes from that side. Every
// leaf sharing a point computes it from the same group in the same order, so the duplicates
// are equal, and each thread writes only its own brick: no ownership, no read-back of the
// radiance textures, no second copy of the bricks.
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
#include "lib/radiance_images.glsl"
#include "lib/leaf_values.glsl"
layout(binding = SVO_TEX_RADIANCE_OPACITY) uniform sampler3D opacityPool;

uniform uvec3 brickGrid;
uniform uint level;

const float kPi = 3.14159265358979;

// The own radiance of the leaf whose brick starts at texel `origin`.
vec3 leafRadiance(ivec3 origin) {
  uint brick = svoBrickIndex(uvec3(origin / SVO_BRICK_SIZE), brickGrid);
  OwnValue own = loadLeafValue(brick);
  vec4 albedo = own.albedo;
  vec4 emission = own.emission;
  uint base = brick * SVO_INJECTION_WORDS;
  // The lights' irradiance, and what a bounce gathered (0 without one: radiance_bounce.comp).
  vec3 irradiance = vec3(uintBitsToFloat(injection[base]), uintBitsToFloat(injection[base + 1u]),
                         uintBitsToFloat(injection[base + 2u])) +
                    vec3(uintBitsToFloat(injection[base + 3u]), uintBitsToFloat(injection[base + 4u]),
                         uintBitsToFloat(injection[base + 5u]));
  // Both are premultiplied by the opacity already.
  return emission.rgb + albedo.rgb / kPi * irradiance;
}

void main() {
  uint node;
  if (!workNode(node)) return;
  if ((nodes[node].child & SVO_NODE_LEAF) == 0u) return;
  ivec3 origin = ivec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE);
  ivec3 around[27];
  gatherAround(node, level, around);
  // Own radiance and opacity of the 27 leaves around; 0 where there is none.
  vec3 c[27];
  vec3 alpha[27];
  for (int n = 0; n < 27; ++n) {
    bool leaf = around[n].x >= 0;
    c[n] = leaf ? leafRadiance(around[n]) : vec3(0.0);
    alpha[n] = leaf ? texelFetch(opacityPool, around[n] + 1, 0).xyz : vec3(0.0);
  }
  // Per direction d along `axis`, with u and v the other two axes: the faces across the
  // axis first (face[]: at axis offset -1 the slab of the lower face's pair, 0 the leaf's own
  // value, +1 the slab of the upper face's pair, for every (u, v) cell around), then the
  // mean of the sharing leaves across u, then across v, each a mean of two (lower + upper)
  // or the one cell on the axes the sample does not lie across. The mean over a sample's
  // group is thus taken in the same order of the same cells by every leaf sharing it.
  vec3 face[27];
  vec3 acrossU[27];
  for (int d = 0; d < 6; ++d) {
    int axis = d / 2;
    bool negative = (d & 1) != 0;
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    ivec3 e = ivec3(0);
    e[axis] = 1;
    ivec3 eu = ivec3(0);
    eu[u] = 1;
    ivec3 ev = ivec3(0);
    ev[v] = 1;
    int sa = e.x + 3 * e.y + 9 * e.z, su = eu.x + 3 * eu.y + 9 * eu.z, sv = ev.x + 3 * ev.y + 9 * ev.z;
    for (int j = 0; j < 9; ++j) {
      int mid = 13 + (j % 3 - 1) * su + (j / 3 - 1) * sv;  // the cell (0, qu, qv)
      int lo = mid - sa, hi = mid + sa;
      // + travels from the lower voxel into the upper one.
      face[3 * j] = negative ? svoSlabRadiance(c[mid], alpha[mid][axis], c[lo], alpha[lo][axis])
                             : svoSlabRadiance(c[lo], alpha[lo][axis], c[mid], alpha[mid][axis]);
      face[3 * j + 1] = c[mid];
      face[3 * j + 2] = negative ? svoSlabRadiance(c[hi], alpha[hi][axis], c[mid], alpha[mid][axis])
                                 : svoSlabRadiance(c[mid], alpha[mid][axis], c[hi], alpha[hi][axis]);
    }
    // face and acrossU index: axis offset + 1 + 3 (u + 1) + 9 (v + 1), in (axis, u, v) order.
    for (int k = 0; k < 27; ++k) {
      int ou = (k / 3) % 3 - 1;
      int own = k - 3 * ou;  // the same place at u offset 0
      acrossU[k] = ou == 0 ? face[own] : (face[k] + face[own]) * 0.5;
    }
    for (int k = 0; k < 27; ++k) {
      int oa = k % 3 - 1, ou = (k / 3) % 3 - 1, ov = k / 9 - 1;
      int own = k - 9 * ov;
      vec3 value = ov == 0 ? acrossU[own] : (acrossU[k] + acrossU[own]) * 0.5;
      storeRadiance(d, origin + 1 + oa * e + ou * eu + ov * ev, value);
    }
  }
}
