// Bindings shared by the voxelization stages.
#include "shared/bindings.h"
#include "shared/tri_box_overlap.h"
#include "shared/voxelize_params.h"

layout(std140, binding = SVO_BIND_VOXELIZE_PARAMS) uniform VoxelizeParamsBlock {
  VoxelizeParams params;
};

// Swizzle so that the dominant axis becomes z: x-dominant -> (y, z, x), y-dominant ->
// (z, x, y), z-dominant -> (x, y, z); and back.
vec3 swizzleToDominant(vec3 p, uint axis) {
  return axis == 0u ? p.yzx : (axis == 1u ? p.zxy : p);
}
vec3 swizzleFromDominant(vec3 p, uint axis) {
  return axis == 0u ? p.zxy : (axis == 1u ? p.yzx : p);
}

// Grid::toGrid on the host computes the same two roundings, (world - origin) then * scale;
// `precise` keeps the compiler from rewriting it (as world * scale - origin * scale, or
// fused), so that both voxelizers test bit-identical grid-space vertices.
vec3 toGridSpace(vec3 world) {
  precise vec3 g = (world - params.gridOriginScale.xyz) * params.gridOriginScale.w;
  return g;
}

// The scene's vertex buffer read as storage: GpuVertex is 8 floats (position, normal, uv).
layout(std430, binding = SVO_BIND_SCENE_VERTICES) readonly restrict buffer SceneVertices {
  float sceneVertices[];
};

vec3 vertexPosition(uint v) {
  uint o = v * 8u;
  return vec3(sceneVertices[o], sceneVertices[o + 1u], sceneVertices[o + 2u]);
}
vec3 vertexNormal(uint v) {
  uint o = v * 8u + 3u;
  return vec3(sceneVertices[o], sceneVertices[o + 1u], sceneVertices[o + 2u]);
}
vec2 vertexUv(uint v) {
  uint o = v * 8u + 6u;
  return vec2(sceneVertices[o], sceneVertices[o + 1u]);
}
