// Border transfer for one level. One thread per node with a brick reads the level's staged
// bricks (each node's own values) and writes the final brick: its centre sample unchanged,
// and every boundary sample, which the bricks of neighbouring nodes duplicate, set to the
// average over all nodes sharing that point (2 on a face, 4 on an edge, 8 at a corner),
// nodes without a brick counting as 0. The sharing nodes are found along the neighbour
// pointers and summed in one fixed order, so every duplicate gets exactly the same value.
#include "lib/work_nodes.glsl"
#include "lib/octree_neighbours.glsl"
#include "lib/border_share.glsl"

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
  ivec3 around[27];
  gatherAround(node, level, around);
  for (int s = 0; s < 27; ++s) {
    ivec3 texels[8];
    int members;
    int found = sharedTexels(s, around, texels, members);
    vec4 albedo = vec4(0.0), normal = vec4(0.0), emission = vec4(0.0), opacity = vec4(0.0);
    for (int g = 0; g < found; ++g) {
      albedo += texelFetch(albedoStaged, texels[g], 0);
      normal += texelFetch(normalStaged, texels[g], 0);
      emission += texelFetch(emissionStaged, texels[g], 0);
      opacity += texelFetch(opacityStaged, texels[g], 0);
    }
    float w = 1.0 / float(members);
    ivec3 t = origin + ivec3(s % 3, (s / 3) % 3, s / 9);
    imageStore(albedoOut, t, svoQuantizeUnorm8(albedo * w));
    imageStore(normalOut, t, svoQuantizeUnorm8(normal * w));
    imageStore(emissionOut, t, emission * w);
    imageStore(opacityOut, t, svoQuantizeUnorm8(opacity * w));
  }
}
