// Compositing, one thread per pixel:
//   linear  = emission + ao' (wDirect direct + wIndirect indirectDiffuse albedo + wGlossy glossy)
//   ao'     = mix(1, ao, wAo)
//   display = srgb(toneMap(linear * 2^ev))
// The indirect inputs may have any size; they are sampled bilinearly at the pixel centres.
#include "shared/bindings.h"
#include "render/tonemap.glsl"

#include "shared/dispatch.h"
layout(local_size_x = SVO_IMAGE_TILE, local_size_y = SVO_IMAGE_TILE) in;

layout(binding = SVO_TEX_COMPOSITE_DIRECT) uniform sampler2D directTexture;
layout(binding = SVO_TEX_COMPOSITE_EMISSION) uniform sampler2D emissionTexture;
layout(binding = SVO_TEX_COMPOSITE_ALBEDO) uniform sampler2D albedoTexture;
layout(binding = SVO_TEX_COMPOSITE_DIFFUSE) uniform sampler2D indirectDiffuseTexture;
layout(binding = SVO_TEX_COMPOSITE_GLOSSY) uniform sampler2D glossyTexture;
layout(binding = SVO_TEX_COMPOSITE_AO) uniform sampler2D aoTexture;
layout(rgba32f, binding = SVO_IMG_COMPOSITE_LINEAR) uniform writeonly restrict image2D linearImage;
layout(rgba8, binding = SVO_IMG_COMPOSITE_DISPLAY) uniform writeonly restrict image2D displayImage;

layout(location = 0) uniform vec4 uWeights;  // direct, indirect diffuse, glossy, ao
layout(location = 1) uniform float uExposure;  // 2^ev
layout(location = 2) uniform int uToneMap;     // SVO_TONEMAP_*

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(linearImage);
  if (any(greaterThanEqual(px, size))) return;
  vec2 uv = (vec2(px) + 0.5) / vec2(size);
  vec3 direct = texelFetch(directTexture, px, 0).rgb;
  vec3 emission = texelFetch(emissionTexture, px, 0).rgb;
  vec3 albedo = texelFetch(albedoTexture, px, 0).rgb;
  vec3 indirect = texture(indirectDiffuseTexture, uv).rgb;
  vec3 glossy = texture(glossyTexture, uv).rgb;
  float ao = mix(1.0, texture(aoTexture, uv).r, uWeights.w);
  vec3 c = emission + ao * (uWeights.x * direct + uWeights.y * indirect * albedo +
                            uWeights.z * glossy);
  imageStore(linearImage, px, vec4(c, 1.0));
  imageStore(displayImage, px, vec4(srgbEncode(toneMap(c * uExposure, uToneMap)), 1.0));
}
