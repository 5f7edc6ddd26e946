// Light injection, step 2, one dispatch per light after its texels were added
// (light_injection.comp): one thread per leaf adds this light's irradiance to each of its
// voxels' totals and clears the light's sums. Where texels landed, the irradiance is their mean.
// Where none did, the light view's texels were too sparse for the leaf (grazing angles, a
// wide spot's perspective, fine octrees), or the light does not see it: the light is then
// evaluated at the leaf's centre with its normal, E = I spot |n.l| / d^2 (or E0 |n.l|), times
// the shadow map's visibility, so that a lit leaf never stays dark for lack of a texel and a
// shadowed one stays dark. SVO_LIGHT_TYPE: 0 point, 1 spot, 2 directional.
#ifndef SVO_LIGHT_TYPE
#error "light_injection_resolve.comp needs SVO_LIGHT_TYPE (0 point, 1 spot, 2 directional)"
#endif
#include "shared/bindings.h"
#include "shared/brick.h"
#include "shared/dispatch.h"
#include "shared/light_params.h"
#include "shared/octree.h"
#include "shared/radiance.h"
#include "shared/voxel_fragment.h"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std140, binding = SVO_BIND_LIGHT_PARAMS) uniform LightBlock { LightParams light; };
layout(std430, binding = SVO_BIND_INJECTION) restrict buffer Injection { uint injection[]; };
#ifdef SVO_DENSE_STORE
// Dense-store hook (docs/dense.md): one thread per slot of the dense store's voxel list
// (SVO_BIND_DENSE_VOXELS), its normal from the dense normal texture; the rest is the octree's code.
#include "lib/dense_slots.glsl"
layout(binding = SVO_TEX_VOXEL_NORMAL) uniform sampler3D denseNormal;
#else
#include "lib/work_nodes.glsl"
layout(std430, binding = SVO_BIND_NODE_POOL) readonly restrict buffer NodePool {
  OctreeNode nodes[];
};
layout(std430, binding = SVO_BIND_NODE_POSITIONS) readonly restrict buffer NodePositions {
  uint positions[];
};
#include "lib/leaf_values.glsl"
#endif
#if SVO_LIGHT_TYPE == 0
layout(binding = SVO_TEX_SHADOW_MAP) uniform samplerCubeShadow shadowMap;
#else
layout(binding = SVO_TEX_SHADOW_MAP) uniform sampler2DShadow shadowMap;
#endif

uniform uvec3 brickGrid;
uniform vec3 gridOrigin;
uniform float leafSize;  // a voxel's size in world units
uniform int gather;      // evaluate the light at leaves without texels (1) or not (0)

#include "render/shadow_lookup.glsl"

float spotFactor(float cosAngle) { return smoothstep(light.spotCos.y, light.spotCos.x, cosAngle); }

// n4: the leaf's mean normal, (n * 0.5 + 0.5) * opacity and opacity; p: its leaf position.
vec3 gatherLight(vec4 n4, uvec3 p) {
  vec3 n = n4.a > 0.0 ? (n4.rgb / n4.a) * 2.0 - 1.0 : vec3(0.0);
  vec3 centre = gridOrigin + (vec3(p) + 0.5) * leafSize;
  vec3 l;
  vec3 irradiance = light.radiantColor.rgb;
  float distanceToLight = 1.0;
  if (light.type == SVO_LIGHT_DIRECTIONAL) {
    l = -light.direction.xyz;
  } else {
    vec3 d = light.position.xyz - centre;
    distanceToLight = length(d);
    if (distanceToLight <= 0.0) return vec3(0.0);
    l = d / distanceToLight;
    irradiance /= distanceToLight * distanceToLight;
    if (light.type == SVO_LIGHT_SPOT) irradiance *= spotFactor(dot(-l, light.direction.xyz));
  }
  // Surfaces are two-sided: the normal is turned towards the light, as in the light views.
  // A leaf whose fragments' normals cancel has no direction: it takes the light as facing it.
  float cosine = dot(n, n) > 0.01 ? abs(dot(normalize(n), l)) : 1.0;
  if (cosine <= 0.0 || all(equal(irradiance, vec3(0.0)))) return vec3(0.0);
  vec3 facing = dot(n, n) > 0.01 ? normalize(n) * sign(dot(n, l)) : l;
  // The surface lies somewhere in the voxel: look it up from the voxel's side facing the
  // light (half a voxel diagonal towards it), so that the leaf's own surface does not shadow
  // it.
  vec3 probe = centre + l * (0.87 * leafSize);
  // Only a leaf the shadow map sees as wholly lit gathers: partial visibility means the probe
  // lies near an occluder's silhouette in the light's view, where PCF taps reach past it
  // (light through the corner of a closed box, measured in the tests); such leaves have
  // texels where they are truly lit.
  float v = light.shadows == 1u ? visibility(probe, facing, distanceToLight) : 1.0;
  return v >= 0.999 ? irradiance * cosine : vec3(0.0);
}

// Adds this light's mean over the texels of the voxel whose sums start at injection[base] to
// the voxel's total (or, where none landed and `gather` is on, the light at the voxel with
// normal n4, position p) and clears the light's sums.
void resolveVoxel(uint base, vec4 n4, uvec3 p, bool canGather) {
  uint texels = injection[base + 6u];
  vec3 e = vec3(0.0);
  if (texels > 0u) {
    e = vec3(uintBitsToFloat(injection[base + 3u]), uintBitsToFloat(injection[base + 4u]),
             uintBitsToFloat(injection[base + 5u])) / float(texels);
  } else if (gather != 0 && canGather) {
    e = gatherLight(n4, p);
  }
  for (uint c = 0u; c < 3u; ++c) {
    injection[base + c] = floatBitsToUint(uintBitsToFloat(injection[base + c]) + e[c]);
    injection[base + 3u + c] = 0u;
  }
  injection[base + 6u] = 0u;
}

void main() {
#ifdef SVO_DENSE_STORE
  uint slot = svoThreadIndex();
  if (slot >= min(voxelCount, slotCapacity)) return;
  uvec3 p = svoUnpackPosition(voxels[slot]);
  if (!insideGrid(p)) return;
  resolveVoxel(slot * SVO_INJECTION_WORDS, texelFetch(denseNormal, ivec3(p), 0), p, true);
#else
  uint node;
  if (!workNode(node)) return;
  if ((nodes[node].child & SVO_NODE_LEAF) == 0u) return;
  uint brick = svoBrickIndex(svoUnpackBrick(nodes[node].brick), brickGrid);
  uvec3 first = svoUnpackPosition(positions[node]) << SVO_LEAF_VOXEL_SHIFT;
  // Each of the leaf's voxels (empty ones gather nothing: no normal, no opacity).
  for (uint slot = 0u; slot < SVO_VOXELS_PER_LEAF; ++slot) {
    uint voxel = voxelIndex(brick, slot);
    if (voxel == SVO_NO_VOXEL) continue;
    uvec3 p = first + uvec3(slot & 1u, (slot >> 1u) & 1u, (slot >> 2u) & 1u);
    OwnValue own = loadLeafValue(voxel);
    resolveVoxel(voxel * SVO_INJECTION_WORDS, own.normal, p, own.albedo.a > 0.0);
  }
#endif
}
