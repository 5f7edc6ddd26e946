// Radiance mipmap, one level, bottom-up: one thread per subdivided node filters its six
// direction textures from the 5x5x5 lattice of its children's (lib/brick_lattice.glsl).
// For direction d along an axis, each lattice row through a sample along that axis is split
// into two half-steps, composed front to back in the direction of travel (seed thesis eq.
// 3.1, premultiplied: c' = c1 + (1 - a1) c2), with the half-steps' opacities from the brick
// pool's directional opacity; the rows are then averaged with the [1 2 1]/4 Gaussian across
// them, normalised over the rows inside the lattice, as the opacity mipmap does.
#include "lib/work_nodes.glsl"
#include "lib/octree_neighbours.glsl"
#include "lib/brick_lattice.glsl"
#include "lib/radiance_images.glsl"

layout(local_size_x = 64) in;

// Six samplers by name, not an array: indexing a sampler array in a loop is not reliable.
layout(binding = 0) uniform sampler3D inXp;
layout(binding = 1) uniform sampler3D inXn;
layout(binding = 2) uniform sampler3D inYp;
layout(binding = 3) uniform sampler3D inYn;
layout(binding = 4) uniform sampler3D inZp;
layout(binding = 5) uniform sampler3D inZn;
layout(binding = 6) uniform sampler3D opacityPool;

// Radiance of direction d (rgb) and opacity along `axis` (a) at lattice point a.
vec4 latticeValue(int d, int axis, ivec3 a) {
  ivec3 t = latticeTexel(a);
  if (t.x < 0) return vec4(0.0);
  vec3 r = d == 0   ? texelFetch(inXp, t, 0).rgb
           : d == 1 ? texelFetch(inXn, t, 0).rgb
           : d == 2 ? texelFetch(inYp, t, 0).rgb
           : d == 3 ? texelFetch(inYn, t, 0).rgb
           : d == 4 ? texelFetch(inZp, t, 0).rgb
                    : texelFetch(inZn, t, 0).rgb;
  return vec4(r, texelFetch(opacityPool, t, 0)[axis]);
}

void main() {
  uint node;
  if (!workNode(node)) return;
  uint word = nodes[node].child;
  if ((word & SVO_NODE_SUBDIVIDE) == 0u) return;
  loadChildren(word & SVO_NODE_CHILD_MASK);
  ivec3 origin = ivec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE);

  for (int d = 0; d < 6; ++d) {
    int axis = d / 2;
    bool negative = (d & 1) != 0;
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int s = 0; s < 27; ++s) {
      ivec3 centre = 2 * ivec3(s % 3, (s / 3) % 3, s / 9);
      vec3 sum = vec3(0.0);
      float total = 0.0;
      for (int du = -1; du <= 1; ++du) {
        for (int dv = -1; dv <= 1; ++dv) {
          ivec3 base = centre;
          base[u] += du;
          base[v] += dv;
          if (!insideLattice(base)) continue;
          ivec3 below = base, above = base;
          below[axis] -= 1;
          above[axis] += 1;
          vec4 r0 = latticeValue(d, axis, base);
          vec4 rm = insideLattice(below) ? latticeValue(d, axis, below) : r0;
          vec4 rp = insideLattice(above) ? latticeValue(d, axis, above) : r0;
          vec4 h1 = 0.5 * (rm + r0), h2 = 0.5 * (r0 + rp);
          // Front to back along the direction of travel: + meets the lower half first.
          vec3 composed = negative ? h2.rgb + (1.0 - h2.a) * h1.rgb : h1.rgb + (1.0 - h1.a) * h2.rgb;
          float w = latticeWeight(du) * latticeWeight(dv);
          sum += w * composed;
          total += w;
        }
      }
      storeRadiance(d, origin + centre / 2, sum / total);
    }
  }
}
