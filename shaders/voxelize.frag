// Voxelization, fragment stage: for the voxel column under this pixel, runs the exact
// Schwarz & Seidel triangle/voxel test (shared with the CPU reference) on the voxels the
// triangle's plane crosses, and appends one voxel fragment per overlapping voxel through an
// atomic counter. The counting pass only counts; the writing pass stores.
#include "lib/voxelize_common.glsl"
#include "shared/tri_box_overlap.h"
#include "shared/voxel_fragment.h"

flat in vec4 gClipBox;
flat in uint gAxis;
flat in uint gTriangle;

layout(binding = 0) uniform atomic_uint fragmentCounter;
layout(std430, binding = 0) writeonly restrict buffer FragmentBuffer { VoxelFragment fragments[]; };
layout(binding = 0) uniform sampler2D albedoTexture;

// Barycentric coordinates of p's projection onto the triangle's plane.
vec3 barycentric(vec3 p, vec3 a, vec3 b, vec3 c) {
  vec3 e0 = b - a, e1 = c - a, d = p - a;
  float d00 = dot(e0, e0), d01 = dot(e0, e1), d11 = dot(e1, e1);
  float d20 = dot(d, e0), d21 = dot(d, e1);
  float den = d00 * d11 - d01 * d01;
  if (den <= 0.0) return vec3(1.0 / 3.0);
  float v = (d11 * d20 - d01 * d21) / den;
  float w = (d00 * d21 - d01 * d20) / den;
  return clamp(vec3(1.0 - v - w, v, w), 0.0, 1.0);
}

void main() {
  vec2 c = gl_FragCoord.xy;
  if (any(lessThan(c, gClipBox.xy)) || any(greaterThan(c, gClipBox.zw))) discard;

  uint v0 = 3u * gTriangle;
  vec3 gV0 = toGridSpace(vertexPosition(v0));
  vec3 gV1 = toGridSpace(vertexPosition(v0 + 1u));
  vec3 gV2 = toGridSpace(vertexPosition(v0 + 2u));
  TriBoxSetup s = svoTriBoxSetup(gV0, gV1, gV2, 0.0f, 1.0f, params.mode);
  vec3 sn = swizzleToDominant(s.n, gAxis);
  vec3 sv = swizzleToDominant(gV0, gAxis);
  float planeD = dot(sn, sv);
  vec2 px = floor(c);
  // Depth of the plane at the four corners of the pixel's column; |sn.z| is the largest
  // normal component, so the plane rises at most one voxel per pixel in each direction.
  float z00 = (planeD - sn.x * px.x - sn.y * px.y) / sn.z;
  float dx = -sn.x / sn.z;
  float dy = -sn.y / sn.z;
  float zMin = z00 + min(dx, 0.0) + min(dy, 0.0);
  float zMax = z00 + max(dx, 0.0) + max(dy, 0.0);
  int R = int(params.resolution);
  // Widened by more than the rounding of the plane at this coordinate; the exact test decides.
  float margin = 1.0e-2 + 1.0e-5 * float(R);
  int zLo = max(0, int(ceil(zMin - margin)) - 1);
  int zHi = min(R - 1, int(floor(zMax + margin)));
  if (px.x < 0.0 || px.y < 0.0 || px.x >= float(R) || px.y >= float(R)) return;

  for (int z = zLo; z <= zHi; ++z) {
    vec3 voxel = swizzleFromDominant(vec3(px, float(z)), gAxis);
    if (svoTriBoxOverlap(s, voxel) == 0u) continue;
    uint index = atomicCounterIncrement(fragmentCounter);
    if (params.writeFragments == 0u || index >= params.capacity) continue;

    vec3 centre = voxel + vec3(0.5);
    vec3 bc = barycentric(centre, gV0, gV1, gV2);
    vec3 albedo = params.albedo.rgb;
    if (params.albedo.a > 0.5) {
      vec2 uv = bc.x * vertexUv(v0) + bc.y * vertexUv(v0 + 1u) + bc.z * vertexUv(v0 + 2u);
      albedo *= textureLod(albedoTexture, uv, 0.0).rgb;
    }
    vec3 normal = bc.x * vertexNormal(v0) + bc.y * vertexNormal(v0 + 1u) +
                  bc.z * vertexNormal(v0 + 2u);
    float len = length(normal);
    normal = len > 1.0e-6 ? normal / len : normalize(s.n);

    VoxelFragment f;
    f.position = svoPackPosition(uvec3(voxel));
    f.albedo = packUnorm4x8(vec4(albedo, 1.0));
    f.normal = packSnorm4x8(vec4(normal, 0.0));
    f.emission = svoPackRgb9e5(params.emission.rgb);
    fragments[index] = f;
  }
}
