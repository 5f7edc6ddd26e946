// The voxel fragment: one record per (triangle, voxel) pair that the voxelization pass
// emits. Shared by the C++ host code and the GLSL passes; std430 layout, 16 bytes.
#ifndef SVO_VOXEL_FRAGMENT_H
#define SVO_VOXEL_FRAGMENT_H
#include "shared/common.h"

SVO_NAMESPACE_BEGIN

// position: x | y << 10 | z << 20 (integer voxel coordinates, up to 1024 per axis).
// albedo:   linear RGB + opacity, RGBA8 unorm (packUnorm4x8).
// normal:   unit normal in xyz, RGBA8 snorm (packSnorm4x8), w = 0.
// emission: linear RGB radiance, RGB9E5 shared exponent (svoPackRgb9e5).
struct VoxelFragment {
  uint position;
  uint albedo;
  uint normal;
  uint emission;
};

SVO_INLINE uint svoPackPosition(uvec3 p) {
  return (p.x & 1023u) | ((p.y & 1023u) << 10u) | ((p.z & 1023u) << 20u);
}

SVO_INLINE uvec3 svoUnpackPosition(uint v) {
  return uvec3(v & 1023u, (v >> 10u) & 1023u, (v >> 20u) & 1023u);
}

// RGB9E5 as in EXT_texture_shared_exponent: 9-bit mantissas, 5-bit exponent, bias 15.
SVO_INLINE uint svoPackRgb9e5(vec3 rgb) {
  const float maxValue = 65408.0f;  // (2^9 - 1) / 2^9 * 2^(31 - 15)
  vec3 c = clamp(rgb, vec3(0.0f), vec3(maxValue));
  float maxC = max(c.x, max(c.y, c.z));
  float expShared = max(-16.0f, floor(log2(max(maxC, 1.0e-30f)))) + 16.0f;
  float denom = exp2(expShared - 24.0f);
  float maxM = floor(maxC / denom + 0.5f);
  if (maxM >= 512.0f) {
    denom *= 2.0f;
    expShared += 1.0f;
  }
  uvec3 m = uvec3(min(floor(c / denom + vec3(0.5f)), vec3(511.0f)));
  return m.x | (m.y << 9u) | (m.z << 18u) | (uint(expShared) << 27u);
}

SVO_INLINE vec3 svoUnpackRgb9e5(uint v) {
  float scale = exp2(float(v >> 27u) - 24.0f);
  return vec3(float(v & 511u), float((v >> 9u) & 511u), float((v >> 18u) & 511u)) * scale;
}

SVO_NAMESPACE_END

#ifdef __cplusplus
static_assert(sizeof(svo::shared::VoxelFragment) == 16, "VoxelFragment is 16 bytes in std430");
static_assert(alignof(svo::shared::VoxelFragment) == 4, "VoxelFragment has 4-byte alignment");
#endif

#endif
