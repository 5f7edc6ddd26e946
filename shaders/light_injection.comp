// Light injection (Crassin et al. 2011): one thread per texel of a light's view (its
// reflective shadow map: the world position and normal of the surface each texel sees)
// computes the light's irradiance at that point, finds the octree leaf holding it, and adds
// the irradiance to the sums of this light of the leaf's voxel there with atomics. The resolve
// (light_injection_resolve.comp) then takes the mean over a leaf's texels, so texels that
// share a voxel are averaged, not added: a voxel's irradiance does not depend on how many
// texels see it; the lights' means add up.
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "shared/light_params.h"
#include "shared/octree.h"
#include "shared/brick.h"
#include "shared/radiance.h"
#ifndef SVO_DENSE_STORE
#include "lib/voxel_map.glsl"
#endif

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std140, binding = SVO_BIND_LIGHT_PARAMS) uniform LightBlock { LightParams light; };
layout(std430, binding = SVO_BIND_NODE_POOL) readonly restrict buffer NodePool {
  OctreeNode nodes[];
};
layout(std430, binding = SVO_BIND_INJECTION) restrict buffer Injection { uint injection[]; };
#ifdef SVO_DENSE_STORE
// Dense-store hook (docs/dense.md): the voxel's slot comes from the dense store's index image
// instead of an octree descent; the sums are per slot.
layout(r32ui, binding = SVO_IMG_LIGHT_DENSE_INDEX) readonly restrict uniform uimage3D denseIndex;
uniform uint slotCount;
#endif
#ifdef SVO_CUBE
layout(rgba32f, binding = SVO_IMG_LIGHT_POSITION) readonly restrict uniform imageCube lightPosition;
layout(rgba16f, binding = SVO_IMG_LIGHT_NORMAL) readonly restrict uniform imageCube lightNormal;
#else
layout(rgba32f, binding = SVO_IMG_LIGHT_POSITION) readonly restrict uniform image2D lightPosition;
layout(rgba16f, binding = SVO_IMG_LIGHT_NORMAL) readonly restrict uniform image2D lightNormal;
#endif

uniform uint resolution;  // texels per side (of each face)
uniform uint faces;       // 6 for a cube map, else 1
uniform uint depth;
uniform uint nodeCount;
uniform uvec3 brickGrid;
uniform vec3 gridOrigin;
uniform float gridScale;  // voxels per world unit

// Adds v to the float stored as bits in injection[i].
void addFloat(uint i, float v) {
  uint old = injection[i];
  uint assumed;
  do {
    assumed = old;
    old = atomicCompSwap(injection[i], assumed, floatBitsToUint(uintBitsToFloat(assumed) + v));
  } while (old != assumed);
}

float spotFalloff(float cosAngle, float cosInner, float cosOuter) {
  return smoothstep(cosOuter, cosInner, cosAngle);
}

void main() {
  uint i = svoThreadIndex();
  if (i >= resolution * resolution * faces) return;
  ivec2 xy = ivec2(i % resolution, (i / resolution) % resolution);
#ifdef SVO_CUBE
  ivec3 at = ivec3(xy, int(i / (resolution * resolution)));
#else
  ivec2 at = xy;
#endif
  vec4 position = imageLoad(lightPosition, at);
  if (position.a < 0.5) return;  // the texel sees no surface
  vec3 p = position.xyz;
  vec3 n = normalize(imageLoad(lightNormal, at).xyz);
  vec3 irradiance = light.radiantColor.rgb;
  vec3 l;
  if (light.type == SVO_LIGHT_DIRECTIONAL) {
    l = -light.direction.xyz;
  } else {
    vec3 d = light.position.xyz - p;
    float r = length(d);
    if (r <= 0.0) return;
    l = d / r;
    irradiance /= r * r;
    if (light.type == SVO_LIGHT_SPOT) {
      irradiance *= spotFalloff(dot(-l, light.direction.xyz), light.spotCos.x, light.spotCos.y);
    }
  }
  irradiance *= max(dot(n, l), 0.0);
  // The leaf at p.
  vec3 g = (p - gridOrigin) * gridScale;
#ifdef SVO_DENSE_STORE
  float R = float(1u << depth);
#else
  float R = float(1u << (depth + SVO_LEAF_VOXEL_SHIFT));  // voxels per axis; depth is the leaf level
#endif
  if (any(lessThan(g, vec3(0.0))) || any(greaterThanEqual(g, vec3(R)))) return;
  uvec3 q = uvec3(g);
#ifdef SVO_DENSE_STORE
  uint slot = imageLoad(denseIndex, ivec3(q)).r;
  if (slot == 0u || slot > slotCount) return;
  uint base = (slot - 1u) * SVO_INJECTION_WORDS;
#else
  uvec3 leaf = q >> SVO_LEAF_VOXEL_SHIFT;
  uint node = svoChildIndex(leaf, depth, 0u);
  for (uint l2 = 1u; l2 < depth; ++l2) {
    uint word = nodes[node].child;
    uint tile = word & SVO_NODE_CHILD_MASK;
    if ((word & SVO_NODE_SUBDIVIDE) == 0u || tile * 8u >= nodeCount) return;
    node = tile * 8u + svoChildIndex(leaf, depth, l2);
  }
  if ((nodes[node].child & SVO_NODE_LEAF) == 0u) return;
  // The sums are per voxel of the leaf; a texel on a voxel without fragments (it sees the
  // surface in a neighbour's part of the leaf) adds to nothing, as an empty voxel gathers none.
  uint voxel = voxelIndex(svoBrickIndex(svoUnpackBrick(nodes[node].brick), brickGrid), svoVoxelSlot(q));
  if (voxel == SVO_NO_VOXEL) return;
  uint base = voxel * SVO_INJECTION_WORDS;
#endif  // SVO_DENSE_STORE
  addFloat(base + 3u, irradiance.r);
  addFloat(base + 4u, irradiance.g);
  addFloat(base + 5u, irradiance.b);
  atomicAdd(injection[base + 6u], 1u);
}
