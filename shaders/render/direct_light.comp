// Direct lighting, one dispatch per light: adds the light's reflected radiance
// f(l, v) E cos(theta_l) V to the direct target, one thread per pixel. E = I / d^2 (point,
// spot, times the spot falloff) or the directional irradiance; V = PCF shadow-map visibility.
// SVO_LIGHT_TYPE selects the shadow sampler: 0 point (cube map), 1 spot, 2 directional.
#ifndef SVO_LIGHT_TYPE
#error "direct_light.comp needs SVO_LIGHT_TYPE (0 point, 1 spot, 2 directional)"
#endif
#include "shared/bindings.h"
#include "render/brdf.glsl"
#include "shared/light_params.h"

#include "shared/dispatch.h"
layout(local_size_x = SVO_IMAGE_TILE, local_size_y = SVO_IMAGE_TILE) in;

layout(std140, binding = SVO_BIND_LIGHT_PARAMS) uniform LightBlock { LightParams light; };
layout(binding = SVO_TEX_G_POSITION) uniform sampler2D gPosition;
layout(binding = SVO_TEX_G_NORMAL) uniform sampler2D gNormal;
layout(binding = SVO_TEX_G_ALBEDO) uniform sampler2D gAlbedo;
#if SVO_LIGHT_TYPE == 0
layout(binding = SVO_TEX_SHADOW_MAP) uniform samplerCubeShadow shadowMap;
#else
layout(binding = SVO_TEX_SHADOW_MAP) uniform sampler2DShadow shadowMap;
#endif
layout(rgba32f, binding = SVO_IMG_DIRECT) uniform restrict image2D directImage;
layout(location = 0) uniform vec3 uCameraPosition;
// Cone soft shadows (ConeTracePass): this light's visibility is channel uConeShadow of
// coneVisibility (sampled at the pixel centre; it may be smaller than the frame) instead of
// the shadow map; -1: the shadow map.
layout(location = 1) uniform int uConeShadow;
layout(binding = SVO_TEX_CONE_VISIBILITY) uniform sampler2D coneVisibility;

#include "render/shadow_lookup.glsl"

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
