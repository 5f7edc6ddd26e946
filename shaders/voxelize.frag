// Voxelization, fragment stage: for the voxel column under this pixel, runs the exact
// Schwarz & Seidel triangle/voxel test (shared with the CPU reference) on the voxels the
// triangle's plane crosses, and appends one voxel fragment per overlapping voxel through an
// atomic counter. The counting pass only counts; the writing pass stores. The attributes come
// from shared/voxel_attributes.h, which the CPU reference (ReferenceValues) runs too.
#include "shared/bindings.h"
#include "lib/voxelize_common.glsl"
#include "shared/tri_box_overlap.h"
#include "shared/voxel_attributes.h"
#include "shared/voxel_fragment.h"

flat in vec4 gClipBox;
flat in uint gAxis;
flat in uint gTriangle;

layout(binding = SVO_BIND_FRAGMENT_COUNTER) uniform atomic_uint fragmentCounter;
layout(std430, binding = SVO_BIND_FRAGMENTS) writeonly restrict buffer FragmentBuffer {
  VoxelFragment fragments[];
};
layout(binding = SVO_TEX_MATERIAL_ALBEDO) uniform sampler2D albedoTexture;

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
#ifdef SVO_VOXELIZE_COUNT
    // The counting program (VoxelizePass): the writing code below is compiled out, so that its
    // cost (the coverage's clip above all) is not paid for a count.
  }
}
#else
    if (params.writeFragments == 0u || index >= params.capacity) continue;

    vec3 bc = svoBarycentric(voxel + vec3(0.5), gV0, gV1, gV2);
    vec3 albedo = params.albedo.rgb;
    if (params.albedo.a > 0.5) {
      vec2 uv = bc.x * vertexUv(v0) + bc.y * vertexUv(v0 + 1u) + bc.z * vertexUv(v0 + 2u);
      albedo *= textureLod(albedoTexture, uv, 0.0).rgb;
    }
    vec3 normal = svoFragmentNormal(bc, vertexNormal(v0), vertexNormal(v0 + 1u),
                                    vertexNormal(v0 + 2u), s.n);

    VoxelFragment f;
    f.position = svoPackPosition(uvec3(voxel));
    // Opacity: the voxel's coverage by the triangle in the conservative mode (the voxels it
    // only touches get 0), compiled into the conservative writing program only
    // (SVO_VOXELIZE_COVERAGE); the thin mode's one voxel per column keeps 1.
#ifdef SVO_VOXELIZE_COVERAGE
    float coverage =
        params.mode == SVO_MODE_CONSERVATIVE ? svoVoxelCoverage(gV0, gV1, gV2, voxel) : 1.0;
#else
    float coverage = 1.0;
#endif
    f.albedo = packUnorm4x8(vec4(albedo, coverage));
    f.normal = packSnorm4x8(vec4(normal, 0.0));
    f.emission = svoPackRgb9e5(params.emission.rgb);
    fragments[index] = f;
  }
}
#endif
