// Radiance mipmap, one level, bottom-up: one thread per subdivided node filters its six
// direction textures from its children's lattice extended into the neighbours' children
// (lib/brick_lattice.glsl), as the opacity mipmap does. For direction d along an axis, each
// lattice row through a sample along that axis composes, front to back in the direction of
// travel, the child slab one step before the sample and the one after it (seed thesis eq.
// 3.1, premultiplied, with the overlapping covers of shared/slab.h), their opacities from
// the brick pool's directional opacity; the rows are then averaged with the [1 2 1]/4
// Gaussian across them, separably (across u, then across v), so that a row or a partial
// sum between two samples is computed once. Shared samples see their whole kernel and are
// computed from the same points in the same order in every node holding them, so the
// duplicates agree without a border transfer.
#include "shared/bindings.h"
#include "lib/work_nodes.glsl"
#include "lib/octree_neighbours.glsl"
#include "lib/brick_lattice.glsl"
#include "lib/radiance_images.glsl"
#include "shared/slab.h"

#include "shared/dispatch.h"
layout(local_size_x = SVO_GROUP_SIZE) in;

// Six samplers by name, not an array: indexing a sampler array in a loop is not reliable.
layout(binding = SVO_TEX_RADIANCE_XP) uniform sampler3D inXp;
layout(binding = SVO_TEX_RADIANCE_XN) uniform sampler3D inXn;
layout(binding = SVO_TEX_RADIANCE_YP) uniform sampler3D inYp;
layout(binding = SVO_TEX_RADIANCE_YN) uniform sampler3D inYn;
layout(binding = SVO_TEX_RADIANCE_ZP) uniform sampler3D inZp;
layout(binding = SVO_TEX_RADIANCE_ZN) uniform sampler3D inZn;
layout(binding = SVO_TEX_RADIANCE_OPACITY) uniform sampler3D opacityPool;
// The leaves' colour (RadiancePool::leafColour), which the level above the leaves reads: a
// leaf's radiance in a direction is its colour times its opacity along that direction's axis.
layout(binding = SVO_TEX_RADIANCE_LEAF) uniform sampler3D leafColour;

uniform uint level;
uniform int leafLayerTexel0;    // the pool's z texel where the leaf colour texture starts
// SVO_CHILDREN_ARE_LEAVES: the variant for the level above the leaves, whose children hold one
// colour: each lattice point's isotropic opacity is fetched once with its directional ones
// (not once per axis), and the + and - directions of an axis read the same values, so the
// variant keeps no second value array (its arrays stay smaller than the other variant's, which
// matters on llvmpipe: docs/benchmarks.md).

// Radiance of direction d at texel t (the six samplers by name).
vec3 fetchRadiance(int d, ivec3 t) {
  switch (d) {
    case 0: return texelFetch(inXp, t, 0).rgb;
    case 1: return texelFetch(inXn, t, 0).rgb;
    case 2: return texelFetch(inYp, t, 0).rgb;
    case 3: return texelFetch(inYn, t, 0).rgb;
    case 4: return texelFetch(inZp, t, 0).rgb;
    default: return texelFetch(inZn, t, 0).rgb;
  }
}

ivec3 texel[SVO_LATTICE_POINTS];
vec3 alpha[SVO_LATTICE_POINTS];
#ifdef SVO_CHILDREN_ARE_LEAVES
float iso[SVO_LATTICE_POINTS];
#endif
// The lattice points that the two directions along an axis read: those one step before or
// after a sample along the axis (odd coordinate on the axis, k = 0..3 for -1, 1, 3, 5), any
// on the other two (i, j = 0..6 for -1..5); index k + 4 (i + 7 j). Their radiance in the +
// and the - direction, and their opacity along the axis.
vec3 valueP[196];
#ifdef SVO_CHILDREN_ARE_LEAVES
#define valueN valueP  // a leaf's radiance is the same both ways along an axis
#else
vec3 valueN[196];
#endif
float alphaAxis[196];
// Rows filtered across u, per direction: sample m (0..2) along the axis, su (0..2) along u,
// lattice j along v; index m + 3 (su + 3 j).
vec3 acrossUP[63];
vec3 acrossUN[63];

ivec3 onAxes(int axis, int u, int v, int pa, int pu, int pv) {
  ivec3 p;
  p[axis] = pa;
  p[u] = pu;
  p[v] = pv;
  return p;
}

vec3 gaussian3(vec3 a, vec3 b, vec3 c) {
  return latticeWeight(-1) * a + latticeWeight(0) * b + latticeWeight(1) * c;
}

void main() {
  uint node;
  if (!workNode(node)) return;
  uint word = nodes[node].child;
  if ((word & SVO_NODE_SUBDIVIDE) == 0u) return;
  loadLattice(node, level);
  ivec3 origin = ivec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE);

  // The lattice's texels and directional opacity, once per node. Points even on all three
  // axes are on no row (every row steps along its axis from an even sample to odd points).
  for (int a = 0; a < SVO_LATTICE_POINTS; ++a) {
    ivec3 p = latticePoint(a);
    bool onRow = ((p.x & 1) | (p.y & 1) | (p.z & 1)) != 0;
    texel[a] = onRow ? latticeTexel(p) : ivec3(-1);
    vec4 o = texel[a].x < 0 ? vec4(0.0) : texelFetch(opacityPool, texel[a], 0);
    alpha[a] = o.xyz;
#ifdef SVO_CHILDREN_ARE_LEAVES
    iso[a] = o.w;
#endif
  }
  // The two directions along an axis share their points and opacities.
  for (int axis = 0; axis < 3; ++axis) {
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int c = 0; c < 196; ++c) {
      int a = latticeIndex(onAxes(axis, u, v, 2 * (c % 4) - 1, (c / 4) % 7 - 1, c / 28 - 1));
      ivec3 t = texel[a];
      alphaAxis[c] = alpha[a][axis];
#ifdef SVO_CHILDREN_ARE_LEAVES
      valueP[c] = iso[a] > 0.0 ? texelFetch(leafColour, t - ivec3(0, 0, leafLayerTexel0), 0).rgb * (alphaAxis[c] / iso[a])
                               : vec3(0.0);
#else
      valueP[c] = t.x < 0 ? vec3(0.0) : fetchRadiance(2 * axis, t);
      valueN[c] = t.x < 0 ? vec3(0.0) : fetchRadiance(2 * axis + 1, t);
#endif
    }
    // The rows through the samples' lattice positions (sample m on the axis, every lattice
    // position across it), composed front to back (+: from point m to m + 1; -: back), then
    // filtered across u ([1 2 1]/4): a row between two samples along u serves both.
    for (int m = 0; m < 3; ++m) {
      for (int j = 0; j < 7; ++j) {
        vec3 rowP[7], rowN[7];
        for (int i = 0; i < 7; ++i) {
          int lo = m + 4 * (i + 7 * j), hi = lo + 1;
          rowP[i] = svoSlabRadiance(valueP[lo], alphaAxis[lo], valueP[hi], alphaAxis[hi]);
          rowN[i] = svoSlabRadiance(valueN[hi], alphaAxis[hi], valueN[lo], alphaAxis[lo]);
        }
        for (int su = 0; su < 3; ++su) {
          acrossUP[m + 3 * (su + 3 * j)] = gaussian3(rowP[2 * su], rowP[2 * su + 1], rowP[2 * su + 2]);
          acrossUN[m + 3 * (su + 3 * j)] = gaussian3(rowN[2 * su], rowN[2 * su + 1], rowN[2 * su + 2]);
        }
      }
    }
    // Then across v, and store.
    for (int m = 0; m < 3; ++m) {
      for (int su = 0; su < 3; ++su) {
        for (int sv = 0; sv < 3; ++sv) {
          int k = m + 3 * (su + 3 * (2 * sv));
          ivec3 t = origin + onAxes(axis, u, v, m, su, sv);
          storeRadiance(2 * axis, t, gaussian3(acrossUP[k], acrossUP[k + 9], acrossUP[k + 18]));
          storeRadiance(2 * axis + 1, t, gaussian3(acrossUN[k], acrossUN[k + 9], acrossUN[k + 18]));
        }
      }
    }
  }
}
