// Dense store, radiance at level 0 (src/dense/DenseRadiance.h): one thread per occupied voxel
// writes its outgoing radiance into all six direction textures, as the octree's leaves do
// (radiance_resolve.comp): the voxel's mean emission plus light injection's irradiance
// (light_injection_resolve.comp) reflected by its mean albedo (Lambert, albedo / pi), both
// opacity-premultiplied; alpha is the voxel's opacity, the same in every direction.
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "shared/radiance.h"
#include "lib/dense_slots.glsl"
#include "lib/dense_images.glsl"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = SVO_BIND_INJECTION) readonly restrict buffer Injection {
  uint injection[];
};
layout(binding = SVO_TEX_VOXEL_ALBEDO) uniform sampler3D albedoIn;
layout(binding = SVO_TEX_VOXEL_EMISSION) uniform sampler3D emissionIn;

const float kPi = 3.14159265358979;

void main() {
  uint s = svoThreadIndex();
  if (s >= min(voxelCount, slotCapacity)) return;
  uvec3 p = svoUnpackPosition(voxels[s]);
  if (!insideGrid(p)) return;
  vec4 albedo = texelFetch(albedoIn, ivec3(p), 0);
  vec4 emission = texelFetch(emissionIn, ivec3(p), 0);
  uint base = s * SVO_INJECTION_WORDS;
  vec3 irradiance = vec3(uintBitsToFloat(injection[base]), uintBitsToFloat(injection[base + 1u]),
                         uintBitsToFloat(injection[base + 2u]));
  vec4 radiance = vec4(emission.rgb + albedo.rgb / kPi * irradiance, albedo.a);
  for (int d = 0; d < 6; ++d) storeDense(d, ivec3(p), radiance);
}
