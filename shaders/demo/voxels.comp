// The octree's nodes of one level L as cubes: one thread per pixel marches its camera ray
// through the octree's cube. At each point it descends from the root towards level L; where
// the descent meets a node without content at level l <= L it jumps to where the ray leaves
// that node's cell, and where it reaches a node of level L the pixel shows the node's brick
// albedo (the mean of its 27 premultiplied samples), shaded by the face the ray entered.
#include "shared/bindings.h"
#include "shared/brick.h"
#include "shared/octree.h"
#include "render/tonemap.glsl"

#include "shared/dispatch.h"
layout(local_size_x = SVO_IMAGE_TILE, local_size_y = SVO_IMAGE_TILE) in;

layout(std430, binding = SVO_BIND_NODE_POOL) readonly restrict buffer NodePool {
  OctreeNode nodes[];
};
layout(binding = SVO_TEX_VOXEL_ALBEDO) uniform sampler3D brickAlbedo;  // albedo * opacity, opacity
layout(rgba8, binding = SVO_IMG_DEMO_VOXELS) writeonly restrict uniform image2D outImage;

uniform mat4 inverseViewProjection;
uniform vec3 cameraPosition;  // world
uniform vec3 gridOrigin;
uniform float gridExtent;
uniform uint depth;  // D
uniform uint level;  // L, 1..D

// Distance along d from u to where the ray leaves the cell of `l` holding leaf position p,
// and the axis it leaves through.
float cellExit(vec3 u, vec3 d, uvec3 p, uint l, out int axis) {
  float R = float(1u << depth);
  float cellLeaves = float(1u << (depth - l));
  vec3 lo = floor(vec3(p) / cellLeaves) * cellLeaves / R;
  float size = cellLeaves / R;
  vec3 t;
  for (int i = 0; i < 3; ++i) {
    t[i] = d[i] > 1e-8 ? (lo[i] + size - u[i]) / d[i] : d[i] < -1e-8 ? (lo[i] - u[i]) / d[i] : 1e30;
  }
  axis = t.x < t.y ? (t.x < t.z ? 0 : 2) : (t.y < t.z ? 1 : 2);
  return max(t[axis], 0.0);
}

vec3 brickColour(uint brick) {
  ivec3 base = ivec3(svoUnpackBrick(brick) * SVO_BRICK_SIZE);
  vec4 sum = vec4(0.0);
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) sum += texelFetch(brickAlbedo, base + ivec3(x, y, z), 0);
  return sum.a > 1e-6 ? sum.rgb / sum.a : vec3(0.5);
}

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(outImage);
  if (any(greaterThanEqual(px, size))) return;
  vec2 ndc = (vec2(px) + 0.5) / vec2(size) * 2.0 - 1.0;
  vec4 far = inverseViewProjection * vec4(ndc, 1.0, 1.0);
  vec3 dirWorld = normalize(far.xyz / far.w - cameraPosition);
  vec3 o = (cameraPosition - gridOrigin) / gridExtent;
  vec3 d = dirWorld;  // the same direction in grid units (a uniform scale)
  // Clip the ray to the unit cube.
  float t0 = 0.0, t1 = 1e30;
  int axis = 0;
  for (int i = 0; i < 3; ++i) {
    if (abs(d[i]) < 1e-8) {
      if (o[i] < 0.0 || o[i] > 1.0) t0 = 2e30;
      continue;
    }
    float a = -o[i] / d[i], b = (1.0 - o[i]) / d[i];
    if (a > b) { float s = a; a = b; b = s; }
    if (a > t0) { t0 = a; axis = i; }
    t1 = min(t1, b);
  }
  vec3 c = vec3(0.03, 0.03, 0.04);
  float R = float(1u << depth);
  float eps = 1e-4 / R;
  float t = t0 + eps;
  for (int guard = 0; guard < 4096 && t < t1; ++guard) {
    vec3 u = o + t * d;
    uvec3 p = uvec3(clamp(u * R, vec3(0.0), vec3(R - 1.0)));
    uint node = svoChildIndex(p, depth, 0u);
    uint emptyAt = 0u;
    for (uint l = 1u; l <= level; ++l) {
      uint word = nodes[node].child;
      if ((word & (SVO_NODE_SUBDIVIDE | SVO_NODE_LEAF)) == 0u) { emptyAt = l; break; }
      if (l == level) break;
      node = (word & SVO_NODE_CHILD_MASK) * 8u + svoChildIndex(p, depth, l);
    }
    if (emptyAt == 0u) {
      vec3 albedo = brickColour(nodes[node].brick);
      vec3 n = vec3(0.0);
      n[axis] = d[axis] > 0.0 ? -1.0 : 1.0;
      float face = axis == 1 ? 1.0 : (axis == 0 ? 0.8 : 0.65);
      float head = max(0.0, dot(n, -d));
      c = srgbEncode(clamp(albedo * (0.35 * face + 0.65 * head * face), 0.0, 1.0));
      break;
    }
    t += cellExit(u, d, p, emptyAt, axis) + eps;
  }
  imageStore(outImage, px, vec4(c, 1.0));
}
