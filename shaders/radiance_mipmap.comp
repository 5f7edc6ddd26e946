// Radiance mipmap, one level, bottom-up: one thread per subdivided node filters its six
// direction textures from its children's lattice extended into the neighbours' children
// (lib/brick_lattice.glsl), as the opacity mipmap does. For direction d along an axis, each
// lattice row through a sample along that axis composes, front to back in the direction of
// travel, the child slab one step before the sample and the one after it (seed thesis eq.
// 3.1, premultiplied, with the overlapping covers of shared/slab.h), their opacities from
// the brick pool's directional opacity; the rows are then averaged with the [1 2 1]/4
// Gaussian across them. Shared samples see their whole kernel, so the
// duplicates agree without a border transfer.
#include "lib/work_nodes.glsl"
#include "lib/octree_neighbours.glsl"
#include "lib/brick_lattice.glsl"
#include "lib/radiance_images.glsl"
#include "shared/slab.h"

layout(local_size_x = 64) in;

// Six samplers by name, not an array: indexing a sampler array in a loop is not reliable.
layout(binding = 0) uniform sampler3D inXp;
layout(binding = 1) uniform sampler3D inXn;
layout(binding = 2) uniform sampler3D inYp;
layout(binding = 3) uniform sampler3D inYn;
layout(binding = 4) uniform sampler3D inZp;
layout(binding = 5) uniform sampler3D inZn;
layout(binding = 6) uniform sampler3D opacityPool;

uniform uint level;

// Radiance of direction d at texel t (the six samplers by name).
vec3 fetchRadiance(int d, ivec3 t) {
  return d == 0   ? texelFetch(inXp, t, 0).rgb
         : d == 1 ? texelFetch(inXn, t, 0).rgb
         : d == 2 ? texelFetch(inYp, t, 0).rgb
         : d == 3 ? texelFetch(inYn, t, 0).rgb
         : d == 4 ? texelFetch(inZp, t, 0).rgb
                  : texelFetch(inZn, t, 0).rgb;
}

ivec3 texel[SVO_LATTICE_POINTS];
vec3 alpha[SVO_LATTICE_POINTS];
vec3 value[SVO_LATTICE_POINTS];

void main() {
  uint node;
  if (!workNode(node)) return;
  uint word = nodes[node].child;
  if ((word & SVO_NODE_SUBDIVIDE) == 0u) return;
  loadLattice(node, level);
  ivec3 origin = ivec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE);

  // The lattice's texels and directional opacity, once per node; each direction then reads
  // its lattice values once (not once per sample and row).
  for (int a = 0; a < SVO_LATTICE_POINTS; ++a) {
    texel[a] = latticeTexel(latticePoint(a));
    alpha[a] = texel[a].x < 0 ? vec3(0.0) : texelFetch(opacityPool, texel[a], 0).xyz;
  }
  for (int d = 0; d < 6; ++d) {
    int axis = d / 2;
    bool negative = (d & 1) != 0;
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    ivec3 step = ivec3(0);
    step[axis] = negative ? -1 : 1;  // towards the back of the row
    for (int a = 0; a < SVO_LATTICE_POINTS; ++a) {
      value[a] = texel[a].x < 0 ? vec3(0.0) : fetchRadiance(d, texel[a]);
    }
    for (int s = 0; s < 27; ++s) {
      ivec3 centre = 2 * ivec3(s % 3, (s / 3) % 3, s / 9);
      vec3 sum = vec3(0.0);
      for (int du = -1; du <= 1; ++du) {
        for (int dv = -1; dv <= 1; ++dv) {
          ivec3 base = centre;
          base[u] += du;
          base[v] += dv;
          int front = latticeIndex(base - step), back = latticeIndex(base + step);
          vec3 row = svoSlabRadiance(value[front], alpha[front][axis], value[back], alpha[back][axis]);
          sum += latticeWeight(du) * latticeWeight(dv) * row;
        }
      }
      storeRadiance(d, origin + centre / 2, sum);
    }
  }
}
