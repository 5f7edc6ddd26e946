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

// Radiance of direction d at texel t (the six samplers by name).
vec3 fetchRadiance(int d, ivec3 t) {
  return d == 0   ? texelFetch(inXp, t, 0).rgb
         : d == 1 ? texelFetch(inXn, t, 0).rgb
         : d == 2 ? texelFetch(inYp, t, 0).rgb
         : d == 3 ? texelFetch(inYn, t, 0).rgb
         : d == 4 ? texelFetch(inZp, t, 0).rgb
                  : texelFetch(inZn, t, 0).rgb;
}

int latticeIndex(ivec3 a) { return a.x + 5 * a.y + 25 * a.z; }

void main() {
  uint node;
  if (!workNode(node)) return;
  uint word = nodes[node].child;
  if ((word & SVO_NODE_SUBDIVIDE) == 0u) return;
  loadChildren(word & SVO_NODE_CHILD_MASK);
  ivec3 origin = ivec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE);

  // The lattice's texels and directional opacity, once per node; each direction then reads
  // its 125 lattice values once (not once per sample and row).
  ivec3 texel[125];
  vec3 alpha[125];
  for (int a = 0; a < 125; ++a) {
    texel[a] = latticeTexel(ivec3(a % 5, (a / 5) % 5, a / 25));
    alpha[a] = texel[a].x < 0 ? vec3(0.0) : texelFetch(opacityPool, texel[a], 0).xyz;
  }
  for (int d = 0; d < 6; ++d) {
    int axis = d / 2;
    bool negative = (d & 1) != 0;
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    vec3 value[125];
    for (int a = 0; a < 125; ++a) {
      value[a] = texel[a].x < 0 ? vec3(0.0) : fetchRadiance(d, texel[a]);
    }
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
          int i0 = latticeIndex(base);
          int im = insideLattice(below) ? latticeIndex(below) : i0;
          int ip = insideLattice(above) ? latticeIndex(above) : i0;
          vec3 c1 = 0.5 * (value[im] + value[i0]), c2 = 0.5 * (value[i0] + value[ip]);
          float a1 = 0.5 * (alpha[im][axis] + alpha[i0][axis]);
          float a2 = 0.5 * (alpha[i0][axis] + alpha[ip][axis]);
          // Front to back along the direction of travel: + meets the lower half first.
          vec3 composed = negative ? c2 + (1.0 - a2) * c1 : c1 + (1.0 - a1) * c2;
          float w = latticeWeight(du) * latticeWeight(dv);
          sum += w * composed;
          total += w;
        }
      }
      storeRadiance(d, origin + centre / 2, sum / total);
    }
  }
}
