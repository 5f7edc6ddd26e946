// Mipmapping, one level, bottom-up (Crassin & Green 2012). One thread per subdivided node
// filters its brick from the 5x5x5 lattice its eight children's bricks form (shared lattice
// points hold equal values after the children's border transfer; points of children without
// a brick are 0). Parent sample (i, j, k) sits on lattice point (2i, 2j, 2k) and takes the
// separable [1 2 1]/4 Gaussian of its 3x3x3 lattice neighbourhood, normalised over the points
// inside the lattice. The directional opacity along each axis first composes, front to back,
// the two half-steps of each lattice row through the sample (seed thesis eq. 3.2:
// a' = a1 + (1 - a1) a2), then takes the Gaussian across the row. The results go to the
// staging textures; the border transfer of this level then writes the pool.
#include "lib/work_nodes.glsl"
#include "lib/octree_neighbours.glsl"
#include "lib/brick_lattice.glsl"

layout(local_size_x = 64) in;

layout(binding = 0) uniform sampler3D albedoPool;
layout(binding = 1) uniform sampler3D normalPool;
layout(binding = 2) uniform sampler3D emissionPool;
layout(binding = 3) uniform sampler3D opacityPool;
layout(rgba8, binding = 0) writeonly restrict uniform image3D albedoOut;
layout(rgba8, binding = 1) writeonly restrict uniform image3D normalOut;
layout(rgba16f, binding = 2) writeonly restrict uniform image3D emissionOut;
layout(rgba8, binding = 3) writeonly restrict uniform image3D opacityOut;

vec4 fetch(sampler3D s, ivec3 t) { return t.x < 0 ? vec4(0.0) : texelFetch(s, t, 0); }

int latticeIndex(ivec3 a) { return a.x + 5 * a.y + 25 * a.z; }

void main() {
  uint node;
  if (!workNode(node)) return;
  uint word = nodes[node].child;
  if ((word & SVO_NODE_SUBDIVIDE) == 0u) return;
  uint childTile = word & SVO_NODE_CHILD_MASK;
  loadChildren(childTile);
  ivec3 origin = ivec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE);

  // Every lattice point read once (not once per sample that needs it).
  vec4 latAlbedo[125], latNormal[125], latEmission[125], latOpacity[125];
  for (int a = 0; a < 125; ++a) {
    ivec3 t = latticeTexel(ivec3(a % 5, (a / 5) % 5, a / 25));
    latAlbedo[a] = fetch(albedoPool, t);
    latNormal[a] = fetch(normalPool, t);
    latEmission[a] = fetch(emissionPool, t);
    latOpacity[a] = fetch(opacityPool, t);
  }

  for (int s = 0; s < 27; ++s) {
    ivec3 centre = 2 * ivec3(s % 3, (s / 3) % 3, s / 9);
    vec4 albedo = vec4(0.0), normal = vec4(0.0), emission = vec4(0.0);
    float opacity = 0.0, total = 0.0;
    vec3 directional = vec3(0.0), directionalTotal = vec3(0.0);
    for (int n = 0; n < 27; ++n) {
      ivec3 d = ivec3(n % 3, (n / 3) % 3, n / 9) - 1;
      ivec3 a = centre + d;
      if (!insideLattice(a)) continue;
      float w = latticeWeight(d.x) * latticeWeight(d.y) * latticeWeight(d.z);
      int i = latticeIndex(a);
      albedo += w * latAlbedo[i];
      normal += w * latNormal[i];
      emission += w * latEmission[i];
      opacity += w * latOpacity[i].w;
      total += w;
    }
    // Directional opacity: per axis, compose each row through the sample front to back.
    for (int axis = 0; axis < 3; ++axis) {
      int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int du = -1; du <= 1; ++du) {
        for (int dv = -1; dv <= 1; ++dv) {
          ivec3 base = centre;
          base[u] += du;
          base[v] += dv;
          if (!insideLattice(base)) continue;
          float r0 = latOpacity[latticeIndex(base)][axis];
          ivec3 below = base, above = base;
          below[axis] -= 1;
          above[axis] += 1;
          float rm = below[axis] >= 0 ? latOpacity[latticeIndex(below)][axis] : r0;
          float rp = above[axis] <= 4 ? latOpacity[latticeIndex(above)][axis] : r0;
          float a1 = 0.5 * (rm + r0), a2 = 0.5 * (r0 + rp);
          float w = latticeWeight(du) * latticeWeight(dv);
          directional[axis] += w * (a1 + (1.0 - a1) * a2);
          directionalTotal[axis] += w;
        }
      }
    }
    ivec3 t = origin + centre / 2;
    imageStore(albedoOut, t, svoQuantizeUnorm8(albedo / total));
    imageStore(normalOut, t, svoQuantizeUnorm8(normal / total));
    imageStore(emissionOut, t, emission / total);
    imageStore(opacityOut, t, svoQuantizeUnorm8(vec4(directional / directionalTotal, opacity / total)));
  }
}
