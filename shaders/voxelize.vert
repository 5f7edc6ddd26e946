// Voxelization, vertex stage: world space to grid space ([0, R]^3, one unit per voxel).
#include "lib/voxelize_common.glsl"

layout(location = 0) in vec3 inPosition;

out VertexData { vec3 gridPosition; } vOut;

void main() {
  vOut.gridPosition = toGridSpace(inPosition);
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
