// Radiance border transfer, in place: every point that the bricks of neighbouring nodes
// duplicate gets the average over the nodes sharing it (nodes without a brick count as 0),
// in all six direction textures. Each shared point is handled by one thread only, that of
// the first node of its sharing group (in the group's fixed order) that has a brick: it
// reads every duplicate, then writes the average to every duplicate. No other thread
// touches those texels, so no staging copy is needed.
#include "lib/work_nodes.glsl"
#include "lib/octree_neighbours.glsl"
#include "lib/border_share.glsl"

layout(local_size_x = 64) in;

#include "lib/radiance_images.glsl"

uniform uint level;

void main() {
  uint node;
  if (!workNode(node)) return;
  if (!hasBrick(node)) return;
  ivec3 origin = ivec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE);
  ivec3 around[27];
  gatherAround(node, level, around);
  for (int s = 0; s < 27; ++s) {
    if (s == 13) continue;  // the centre is nobody else's
    ivec3 texels[8];
    int members;
    int found = sharedTexels(s, around, texels, members);
    // The first duplicate found belongs to the first member with a brick: the owner.
    if (texels[0] != origin + ivec3(s % 3, (s / 3) % 3, s / 9)) continue;
    float w = 1.0 / float(members);
    for (int d = 0; d < 6; ++d) {
      vec3 sum = vec3(0.0);
      for (int g = 0; g < found; ++g) sum += loadRadiance(d, texels[g]);
      for (int g = 0; g < found; ++g) storeRadiance(d, texels[g], sum * w);
    }
  }
}
