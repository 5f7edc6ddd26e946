// Direct lighting, one dispatch per light: adds the light's reflected radiance
// f(l, v) E cos(theta_l) V to the direct target, one thread per pixel. E = I / d^2 (point,
// spot, times the spot falloff) or the directional irradiance; V = PCF shadow-map visibility.
// SVO_LIGHT_TYPE selects the shadow sampler: 0 point (cube map), 1 spot, 2 directional.
#ifndef SVO_LIGHT_TYPE
#error "direct_light.comp needs SVO_LIGHT_TYPE (0 point, 1 spot, 2 directional)"
#endif
#include "render/brdf.glsl"
#include "shared/light_params.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(std140, binding = 0) uniform LightBlock { LightParams light; };
layout(binding = 0) uniform sampler2D gPosition;
layout(binding = 1) uniform sampler2D gNormal;
layout(binding = 2) uniform sampler2D gAlbedo;
#if SVO_LIGHT_TYPE == 0
layout(binding = 3) uniform samplerCubeShadow shadowMap;
#else
layout(binding = 3) uniform sampler2DShadow shadowMap;
#endif
layout(rgba32f, binding = 0) uniform restrict image2D directImage;
layout(location = 0) uniform vec3 uCameraPosition;
// Cone soft shadows (ConeTracePass): this light's visibility is channel uConeShadow of
// coneVisibility (sampled at the pixel centre; it may be smaller than the frame) instead of
// the shadow map; -1: the shadow map.
layout(location = 1) uniform int uConeShadow;
layout(binding = 4) uniform sampler2D coneVisibility;

// Window depth of the face projection (glm::perspective, 90 degrees) for a point whose
// largest coordinate relative to the light is `major`.
float cubeDepth(float major) {
  float n = light.depthRange.x, f = light.depthRange.y;
  float ndc = (f + n) / (f - n) - 2.0 * f * n / ((f - n) * major);
  return 0.5 * ndc + 0.5;
}

// Fraction of the light's shadow-map footprint around p that is lit, in [0, 1]: receiver-
// plane PCF. The receiver is moved along its normal by a few texels (normal offset), then
// (2r+1)^2 taps spread over its tangent plane, one texel apart, each with its own depth
// reference and a hardware-filtered (bilinear) comparison. Taps on the receiver's plane do
// not shadow the receiver itself at grazing angles or across cube-face seams, which fixed
// offsets in the map would.
float visibility(vec3 p, vec3 n, float distanceToLight) {
  int r = int(light.shadowParams.w);
  float taps = float((2 * r + 1) * (2 * r + 1));
  float texelWorld = light.type == SVO_LIGHT_DIRECTIONAL ? light.shadowParams.y
                                                         : light.shadowParams.y * distanceToLight;
  vec3 q = p + n * (light.shadowParams.z * texelWorld);
  vec3 b1 = normalize(cross(n, abs(n.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
  vec3 b2 = cross(n, b1);
  float sum = 0.0;
  for (int j = -r; j <= r; ++j) {
    for (int i = -r; i <= r; ++i) {
      vec3 t = q + (float(i) * b1 + float(j) * b2) * texelWorld;
#if SVO_LIGHT_TYPE == 0
      vec3 d = t - light.position.xyz;
      vec3 a = abs(d);
      sum += texture(shadowMap, vec4(d, cubeDepth(max(a.x, max(a.y, a.z)))));
#else
      vec4 clip = light.viewProjection * vec4(t, 1.0);
      if (clip.w <= 0.0) {
        sum += 1.0;  // behind a spot light: outside its cone anyway
        continue;
      }
      vec3 uvz = clip.xyz / clip.w * 0.5 + 0.5;
      sum += texture(shadowMap, uvz);
#endif
    }
  }
  return sum / taps;
}

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(px, imageSize(directImage)))) return;
  vec4 position = texelFetch(gPosition, px, 0);
  if (position.w == 0.0) return;
  vec3 p = position.xyz;
  vec4 normalRoughness = texelFetch(gNormal, px, 0);
  vec4 albedoF0 = texelFetch(gAlbedo, px, 0);
  vec3 n = normalize(normalRoughness.xyz);
  vec3 v = normalize(uCameraPosition - p);

  vec3 l;
  vec3 irradiance = light.radiantColor.rgb;  // at normal incidence
  float distanceToLight = 1.0;
  if (light.type == SVO_LIGHT_DIRECTIONAL) {
    l = -light.direction.xyz;
  } else {
    vec3 d = light.position.xyz - p;
    distanceToLight = length(d);
    if (distanceToLight <= 0.0) return;
    l = d / distanceToLight;
    irradiance /= distanceToLight * distanceToLight;
    if (light.type == SVO_LIGHT_SPOT) {
      irradiance *= spotFalloff(dot(-l, light.direction.xyz), light.spotCos.x, light.spotCos.y);
    }
  }
  float NoL = dot(n, l);
  if (NoL <= 0.0 || all(equal(irradiance, vec3(0.0)))) return;
  vec3 radiance = evaluateBrdf(n, v, l, albedoF0.rgb, albedoF0.a, normalRoughness.a) *
                  irradiance * NoL;
  if (uConeShadow >= 0) {
    vec2 uv = (vec2(px) + 0.5) / vec2(imageSize(directImage));
    radiance *= textureLod(coneVisibility, uv, 0.0)[uConeShadow];
  } else if (light.shadows == 1u) {
    radiance *= visibility(p, n, distanceToLight);
  }
  imageStore(directImage, px, imageLoad(directImage, px) + vec4(radiance, 0.0));
}
