// Uniform block of the voxelization pass (std140), set once per material draw.
#ifndef SVO_VOXELIZE_PARAMS_H
#define SVO_VOXELIZE_PARAMS_H
#include "shared/common.h"

SVO_NAMESPACE_BEGIN

struct VoxelizeParams {
  vec4 gridOriginScale;  // xyz: world-space grid origin, w: voxels per world unit
  vec4 albedo;           // rgb: linear material albedo, a: 1 when a texture multiplies it
  vec4 emission;         // rgb: linear emitted radiance
  uint resolution;       // R = 2^D voxels per axis
  uint mode;             // SVO_MODE_CONSERVATIVE or SVO_MODE_THIN
  uint capacity;         // fragments the list can hold (writing pass)
  uint writeFragments;   // 0: counting pass, 1: writing pass
  uint firstTriangle;    // index of this draw's first triangle in the vertex buffer
  uint pad0;
  uint pad1;
  uint pad2;
};

SVO_NAMESPACE_END

#ifdef __cplusplus
static_assert(sizeof(svo::shared::VoxelizeParams) == 80, "VoxelizeParams is 80 bytes in std140");
static_assert(offsetof(svo::shared::VoxelizeParams, resolution) == 48, "std140 offset");
static_assert(offsetof(svo::shared::VoxelizeParams, firstTriangle) == 64, "std140 offset");
#endif

#endif
