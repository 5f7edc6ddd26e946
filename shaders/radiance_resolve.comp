// Radiance, leaf level: one thread per leaf writes its outgoing radiance into all six
// direction textures, at every sample of its brick: the leaf's mean emission plus the light
// injection's irradiance (light_injection_resolve.comp) reflected by the leaf's mean albedo (Lambert, albedo / pi),
// both opacity-premultiplied like the brick pool. The leaf's own means are its brick's
// centre sample, which the border transfer leaves alone. The radiance border transfer follows.
#include "lib/work_nodes.glsl"
#include "shared/brick.h"
#include "shared/octree.h"
#include "shared/radiance.h"

layout(local_size_x = 64) in;

layout(std430, binding = 1) readonly restrict buffer NodePool { OctreeNode nodes[]; };
layout(std430, binding = 16) readonly restrict buffer Injection { uint injection[]; };
#include "lib/radiance_images.glsl"
layout(binding = 0) uniform sampler3D albedoPool;
layout(binding = 2) uniform sampler3D emissionPool;

uniform uvec3 brickGrid;

const float kPi = 3.14159265358979;

void main() {
  uint node;
  if (!workNode(node)) return;
  if ((nodes[node].child & SVO_NODE_LEAF) == 0u) return;
  uint brickWord = nodes[node].brick;
  ivec3 origin = ivec3(svoUnpackBrick(brickWord) * SVO_BRICK_SIZE);
  vec4 albedo = texelFetch(albedoPool, origin + 1, 0);
  vec4 emission = texelFetch(emissionPool, origin + 1, 0);
  uint base = svoBrickIndex(svoUnpackBrick(brickWord), brickGrid) * SVO_INJECTION_WORDS;
  vec3 irradiance = vec3(uintBitsToFloat(injection[base]), uintBitsToFloat(injection[base + 1u]),
                         uintBitsToFloat(injection[base + 2u]));
  // Both are premultiplied by the opacity already.
  vec3 radiance = emission.rgb + albedo.rgb / kPi * irradiance;
  for (int s = 0; s < 27; ++s) {
    ivec3 t = origin + ivec3(s % 3, (s / 3) % 3, s / 9);
    for (int d = 0; d < 6; ++d) storeRadiance(d, t, radiance);
  }
}
