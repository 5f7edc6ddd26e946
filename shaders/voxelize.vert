// Voxelization, vertex stage: world space to grid space ([0, R]^3, one unit per voxel).
#include "lib/voxelize_common.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

out VertexData {
  vec3 gridPosition;
  vec3 normal;
  vec2 uv;
} vOut;

void main() {
  vOut.gridPosition = (inPosition - params.gridOriginScale.xyz) * params.gridOriginScale.w;
  vOut.normal = inNormal;
  vOut.uv = inUv;
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
