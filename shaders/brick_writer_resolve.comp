// Leaf write, step 2: one thread per leaf node turns its accumulator into the exact mean
// and writes it to every sample of its brick in the staging textures. The border transfer
// then makes the duplicated samples agree with the neighbours'.
#include "shared/bindings.h"
#include "lib/work_nodes.glsl"
#include "lib/brick_leaf.glsl"

#include "shared/dispatch.h"
layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = SVO_BIND_NODE_POOL) readonly restrict buffer NodePool {
  OctreeNode nodes[];
};
layout(rgba8, binding = SVO_IMG_BRICK_ALBEDO) writeonly restrict uniform image3D albedoOut;
layout(rgba8, binding = SVO_IMG_BRICK_NORMAL) writeonly restrict uniform image3D normalOut;
layout(rgba16f, binding = SVO_IMG_BRICK_EMISSION) writeonly restrict uniform image3D emissionOut;
layout(rgba8, binding = SVO_IMG_BRICK_OPACITY) writeonly restrict uniform image3D opacityOut;

void main() {
  uint node;
  if (!workNode(node)) return;
  if ((nodes[node].child & SVO_NODE_LEAF) == 0u) return;
  LeafValue v = leafMean(nodes[node].brick);
  ivec3 origin = ivec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE);
  for (int s = 0; s < 27; ++s) {
    ivec3 t = origin + ivec3(s % 3, (s / 3) % 3, s / 9);
    imageStore(albedoOut, t, svoQuantizeUnorm8(v.albedo));
    imageStore(normalOut, t, svoQuantizeUnorm8(v.normal));
    imageStore(emissionOut, t, v.emission);
    imageStore(opacityOut, t, svoQuantizeUnorm8(vec4(v.albedo.a)));
  }
}
