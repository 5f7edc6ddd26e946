// The cone-tracing pass of the deferred renderer: one thread per pixel of the (possibly
// reduced) indirect targets reads the G-buffer and traces, through the octree,
//   - the diffuse cones: indirect irradiance / pi (the composite multiplies by albedo) and
//     ambient occlusion;
//   - one glossy cone along the reflected view direction, aperture from the roughness, its
//     radiance weighted by Schlick's Fresnel;
//   - optionally one shadow cone towards each of up to four lights: visibility = 1 - its
//     opacity, the soft alternative to the shadow maps.
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "shared/octree.h"

layout(local_size_x = SVO_IMAGE_TILE, local_size_y = SVO_IMAGE_TILE) in;

layout(std430, binding = SVO_BIND_NODE_POOL) readonly restrict buffer NodePool {
  OctreeNode nodes[];
};
layout(std430, binding = SVO_BIND_CONE_COUNTERS) restrict buffer Counters {
  uint coneSamples;
  uint coneSkips;
};

#include "lib/cone_gather.glsl"

// The G-buffer: rgb world position, a = 1 where covered; rgb normal, a = roughness; rgb
// albedo, a = F0.
layout(binding = SVO_TEX_G_POSITION) uniform sampler2D gPosition;
layout(binding = SVO_TEX_G_NORMAL) uniform sampler2D gNormal;
layout(binding = SVO_TEX_G_ALBEDO) uniform sampler2D gAlbedo;
layout(rgba16f, binding = SVO_IMG_CONE_DIFFUSE) writeonly restrict uniform image2D diffuseOut;
layout(rgba16f, binding = SVO_IMG_CONE_GLOSSY) writeonly restrict uniform image2D glossyOut;
layout(rgba16f, binding = SVO_IMG_CONE_AO) writeonly restrict uniform image2D aoOut;
layout(rgba16f, binding = SVO_IMG_CONE_VISIBILITY) writeonly restrict uniform image2D visibilityOut;

uniform ivec2 targetSize;
uniform ivec2 frameSize;
uniform vec3 cameraPosition;
uniform int doDiffuse;  // diffuse cones (and AO) on
uniform int doGlossy;
uniform int lightCount;        // shadow cones towards these (0: none)
uniform vec4 lightCone[4];     // xyz: point/spot position, or the direction towards a
                               // directional light; w: 1 for directional
uniform float shadowAperture;  // full angle, radians
uniform float glossyRoughness;  // >= 0: the glossy cone's roughness for every pixel (benchmarks)

float glossyAperture(float roughness) {
  float alpha = roughness * roughness;
  return clamp(2.0 * atan(alpha), 3.14159265 / 180.0, 3.14159265 / 2.0);
}

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(px, targetSize))) return;
  ivec2 src = min(ivec2((vec2(px) + 0.5) * vec2(frameSize) / vec2(targetSize)), frameSize - 1);
  vec4 position = texelFetch(gPosition, src, 0);
  vec4 diffuse = vec4(0.0), glossy = vec4(0.0), ao = vec4(1.0), visibility = vec4(1.0);
  if (position.a >= 0.5) {
    vec4 nr = texelFetch(gNormal, src, 0);
    vec3 n = normalize(nr.xyz);
    float f0 = texelFetch(gAlbedo, src, 0).a;
    vec3 p = position.xyz;
    uint samples = 0u, skips = 0u;
    if (doDiffuse != 0) {
      Gather g = gatherDiffuse(p, n);
      diffuse = vec4(g.irradiance / 3.14159265358979, 1.0);
      ao = vec4(g.ao);
      samples += g.samples;
      skips += g.skips;
    }
    if (doGlossy != 0) {
      vec3 v = normalize(cameraPosition - p);
      vec3 r = reflect(-v, n);
      ConeResult c = traceFromSurface(p, n, r, glossyAperture(glossyRoughness >= 0.0 ? glossyRoughness : nr.a));
      float fresnel = f0 + (1.0 - f0) * pow(1.0 - clamp(dot(n, v), 0.0, 1.0), 5.0);
      glossy = vec4(c.radiance * fresnel, 1.0);
      samples += c.samples;
      skips += c.skips;
    }
    for (int i = 0; i < lightCount && i < 4; ++i) {
      vec3 origin = coneOrigin(p, n);
      vec3 towards;
      float distance;
      if (lightCone[i].w > 0.5) {
        towards = normalize(lightCone[i].xyz);
        distance = coneMaxDistance;
      } else {
        vec3 d = coneGridPoint(lightCone[i].xyz) - origin;
        distance = length(d);
        towards = d / max(distance, 1e-6);
      }
      float leaf = 1.0 / float(1u << coneDepth);
      ConeResult c = traceCone(origin, towards, shadowAperture, leaf, distance, coneSurface(n));
      visibility[i] = 1.0 - c.opacity;
      samples += c.samples;
      skips += c.skips;
    }
    atomicAdd(coneSamples, samples);
    atomicAdd(coneSkips, skips);
  }
  imageStore(diffuseOut, px, diffuse);
  imageStore(glossyOut, px, glossy);
  imageStore(aoOut, px, ao);
  imageStore(visibilityOut, px, visibility);
}
