// Scene triangles (GpuGeometry: world-space position, normal, uv) through one view-projection
// matrix: the vertex stage of the shadow-map and G-buffer passes.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(location = 0) uniform mat4 uViewProjection;

out vec3 vPosition;
out vec3 vNormal;
out vec2 vUv;

void main() {
  vPosition = inPosition;
  vNormal = inNormal;
  vUv = inUv;
  gl_Position = uViewProjection * vec4(inPosition, 1.0);
}
