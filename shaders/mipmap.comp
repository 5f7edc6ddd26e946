// Mipmapping, one level, bottom-up (Crassin & Green 2012). One thread per subdivided node
// filters its brick from its children's lattice, extended by one point into the neighbours'
// children (lib/brick_lattice.glsl; points in empty space or outside the grid are 0). Parent
// sample (i, j, k) sits on lattice point (2i, 2j, 2k) and takes the separable [1 2 1]/4
// Gaussian of its 3x3x3 lattice neighbourhood. The directional opacity along each axis
// composes, along each lattice row through the sample, the slabs of the children's lattice
// points one step before and after it, which together are the parent's slab (shared/slab.h:
// their covers overlap), then takes the Gaussian across the rows. Every sample, shared ones too, sees its whole kernel, so every node
// sharing a sample computes the same value from the same lattice points in the same order:
// the duplicates agree with no border transfer, and the results go straight to the pool.
// The opacity brick is always filtered; albedo, normal and emission (SVO_BRICK_ATTRIBUTES) only
// where the attribute bricks are asked for (OctreePipeline::attributes): no frame reads them.
#include "shared/bindings.h"
#include "lib/work_nodes.glsl"
#include "lib/octree_neighbours.glsl"
#include "lib/brick_lattice.glsl"
#include "shared/slab.h"

#include "shared/dispatch.h"
layout(local_size_x = SVO_GROUP_SIZE) in;

#ifdef SVO_BRICK_ATTRIBUTES
layout(binding = SVO_TEX_VOXEL_ALBEDO) uniform sampler3D albedoPool;
layout(binding = SVO_TEX_VOXEL_NORMAL) uniform sampler3D normalPool;
layout(binding = SVO_TEX_VOXEL_EMISSION) uniform sampler3D emissionPool;
layout(rgba8, binding = SVO_IMG_BRICK_ALBEDO) writeonly restrict uniform image3D albedoOut;
layout(rgba8, binding = SVO_IMG_BRICK_NORMAL) writeonly restrict uniform image3D normalOut;
layout(r11f_g11f_b10f, binding = SVO_IMG_BRICK_EMISSION) writeonly restrict uniform image3D emissionOut;
#define SVO_FIRST_KIND 0
#else
#define SVO_FIRST_KIND 3
#endif
layout(binding = SVO_TEX_VOXEL_OPACITY) uniform sampler3D opacityPool;
layout(rgba8, binding = SVO_IMG_BRICK_OPACITY) writeonly restrict uniform image3D opacityOut;

uniform uint level;

ivec3 texel[SVO_LATTICE_POINTS];
vec4 value[SVO_LATTICE_POINTS];

vec4 fetch(int kind, ivec3 t) {
  if (t.x < 0) return vec4(0.0);
#ifdef SVO_BRICK_ATTRIBUTES
  if (kind == 0) return texelFetch(albedoPool, t, 0);
  if (kind == 1) return texelFetch(normalPool, t, 0);
  if (kind == 2) return texelFetch(emissionPool, t, 0);
#endif
  return texelFetch(opacityPool, t, 0);
}

vec4 gaussian(ivec3 centre) {
  vec4 sum = vec4(0.0);
  for (int n = 0; n < 27; ++n) {
    ivec3 d = ivec3(n % 3, (n / 3) % 3, n / 9) - 1;
    sum += latticeWeight(d.x) * latticeWeight(d.y) * latticeWeight(d.z) * value[latticeIndex(centre + d)];
  }
  return sum;
}

// Directional opacity along `axis`: each row through the sample composed along the axis,
// then the Gaussian across the rows.
float directional(ivec3 centre, int axis) {
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  ivec3 step = ivec3(0);
  step[axis] = 1;
  float sum = 0.0;
  for (int du = -1; du <= 1; ++du) {
    for (int dv = -1; dv <= 1; ++dv) {
      ivec3 base = centre;
      base[u] += du;
      base[v] += dv;
      float row = svoSlabOpacity(value[latticeIndex(base - step)][axis], value[latticeIndex(base + step)][axis]);
      sum += latticeWeight(du) * latticeWeight(dv) * row;
    }
  }
  return sum;
}

void main() {
  uint node;
  if (!workNode(node)) return;
  if ((nodes[node].child & SVO_NODE_SUBDIVIDE) == 0u) return;
  loadLattice(node, level);
  ivec3 origin = ivec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE);
  for (int a = 0; a < SVO_LATTICE_POINTS; ++a) texel[a] = latticeTexel(latticePoint(a));

  // One kind at a time: every lattice point read once per node.
  for (int kind = SVO_FIRST_KIND; kind < 4; ++kind) {
    for (int a = 0; a < SVO_LATTICE_POINTS; ++a) value[a] = fetch(kind, texel[a]);
    for (int s = 0; s < 27; ++s) {
      ivec3 centre = 2 * ivec3(s % 3, (s / 3) % 3, s / 9);
      ivec3 t = origin + centre / 2;
      vec4 g = gaussian(centre);
#ifdef SVO_BRICK_ATTRIBUTES
      if (kind == 0) {
        imageStore(albedoOut, t, svoQuantizeUnorm8(g));
        continue;
      }
      if (kind == 1) {
        imageStore(normalOut, t, svoQuantizeUnorm8(g));
        continue;
      }
      if (kind == 2) {
        imageStore(emissionOut, t, vec4(svoQuantizeR11G11B10F(g.rgb), 1.0));
        continue;
      }
#endif
      vec4 o = vec4(directional(centre, 0), directional(centre, 1), directional(centre, 2), g.w);
      imageStore(opacityOut, t, svoQuantizeUnorm8(o));
    }
  }
}
