// Border transfer for one level. One thread per node with a brick reads the level's staged
// bricks (each node's own values) and writes the final brick: its centre sample unchanged,
// and every boundary sample, which the bricks of neighbouring nodes duplicate, set to the
// average over all nodes sharing that point (2 on a face, 4 on an edge, 8 at a corner),
// nodes without a brick counting as 0. The sharing nodes are found along the neighbour
// pointers and summed in one fixed order, so every duplicate gets exactly the same value.
#include "lib/work_nodes.glsl"
#include "lib/octree_neighbours.glsl"
#include "shared/brick.h"

layout(local_size_x = 64) in;

layout(binding = 0) uniform sampler3D albedoStaged;
layout(binding = 1) uniform sampler3D normalStaged;
layout(binding = 2) uniform sampler3D emissionStaged;
layout(binding = 3) uniform sampler3D opacityStaged;
layout(rgba8, binding = 0) writeonly restrict uniform image3D albedoOut;
layout(rgba8, binding = 1) writeonly restrict uniform image3D normalOut;
layout(rgba16f, binding = 2) writeonly restrict uniform image3D emissionOut;
layout(rgba8, binding = 3) writeonly restrict uniform image3D opacityOut;

uniform uint level;

void main() {
  uint node;
  if (!workNode(node)) return;
  if (!hasBrick(node)) return;
  ivec3 origin = ivec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE);
  // The brick origins of the 27 nodes around this one (offsets -1..1), found once; x < 0
  // where there is no node or no brick.
  ivec3 around[27];
  for (int n = 0; n < 27; ++n) {
    ivec3 delta = ivec3(n % 3, (n / 3) % 3, n / 9) - 1;
    uint m = n == 13 ? node : offsetNode(node, level, delta);
    around[n] = hasBrick(m) ? ivec3(svoUnpackBrick(nodes[m].brick) * SVO_BRICK_SIZE) : ivec3(-1);
  }
  for (int s = 0; s < 27; ++s) {
    ivec3 o = ivec3(s % 3, (s / 3) % 3, s / 9) - 1;  // sample offset from the centre
    // The sharing group spans, on each axis with o != 0, this node and the one towards o.
    // This node's place in the group: 1 on axes where the other node is below (o < 0).
    ivec3 own = ivec3(lessThan(o, ivec3(0)));
    ivec3 span = abs(o);
    vec4 albedo = vec4(0.0), normal = vec4(0.0), emission = vec4(0.0), opacity = vec4(0.0);
    int members = 0;
    for (int g = 0; g < 8; ++g) {
      ivec3 beta = ivec3(g & 1, (g >> 1) & 1, (g >> 2) & 1);
      if (any(greaterThan(beta, span))) continue;
      ++members;
      ivec3 delta = beta - own;
      ivec3 other = around[(delta.x + 1) + 3 * (delta.y + 1) + 9 * (delta.z + 1)];
      if (other.x < 0) continue;
      // The shared point seen from the other node: this node's sample o, moved by two per node.
      ivec3 t = other + o - 2 * delta + 1;
      albedo += texelFetch(albedoStaged, t, 0);
      normal += texelFetch(normalStaged, t, 0);
      emission += texelFetch(emissionStaged, t, 0);
      opacity += texelFetch(opacityStaged, t, 0);
    }
    float w = 1.0 / float(members);
    ivec3 t = origin + o + 1;
    imageStore(albedoOut, t, svoQuantizeUnorm8(albedo * w));
    imageStore(normalOut, t, svoQuantizeUnorm8(normal * w));
    imageStore(emissionOut, t, emission * w);
    imageStore(opacityOut, t, svoQuantizeUnorm8(opacity * w));
  }
}
