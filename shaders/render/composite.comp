// Compositing, one thread per pixel:
//   linear  = emission + ao' (wDirect direct + wIndirect indirectDiffuse albedo + wGlossy glossy)
//   ao'     = mix(1, ao, wAo)
//   display = srgb(toneMap(linear * 2^ev))
// The indirect inputs may have any size. The frame's size: read texel for pixel. Smaller (the
// cones traced at --indirect-scale N): upsampled, either bilinearly at the pixel centres or,
// with uEdgeAware, by joint bilateral weights (below).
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
layout(binding = SVO_TEX_COMPOSITE_POSITION) uniform sampler2D gPositionTexture;
layout(binding = SVO_TEX_COMPOSITE_NORMAL) uniform sampler2D gNormalTexture;
layout(rgba32f, binding = SVO_IMG_COMPOSITE_LINEAR) uniform writeonly restrict image2D linearImage;
layout(rgba8, binding = SVO_IMG_COMPOSITE_DISPLAY) uniform writeonly restrict image2D displayImage;

layout(location = 0) uniform vec4 uWeights;  // direct, indirect diffuse, glossy, ao
layout(location = 1) uniform float uExposure;  // 2^ev
layout(location = 2) uniform int uToneMap;     // SVO_TONEMAP_*
layout(location = 3) uniform int uEdgeAware;   // 1: edge-aware upsampling of smaller inputs

// The frame pixel at which cone_trace.comp traced texel t of a target of size `low`.
ivec2 tracedPixel(ivec2 t, ivec2 low, ivec2 frame) {
  return min(ivec2((vec2(t) + 0.5) * vec2(frame) / vec2(low)), frame - 1);
}

// An indirect input at pixel px. Edge-aware (joint bilateral upsampling): the four texels
// around the pixel, each with its bilinear weight times how well the surface it was traced on
// matches the pixel's: its normal (dot^8) and its distance from the pixel's tangent plane
// relative to its distance from the pixel (exp(-(r / 0.1)^2): a texel on the same plane
// weighs fully, one across a crease or a depth step next to nothing). Texels that saw the
// background weigh 0. When no texel matches, the best-matching one is taken.
vec4 indirectAt(sampler2D tex, ivec2 px, ivec2 frame, vec2 uv) {
  ivec2 low = textureSize(tex, 0);
  if (low == frame) return texelFetch(tex, px, 0);
  if (uEdgeAware == 0 || low.x * low.y <= 1) return texture(tex, uv);
  vec4 p = texelFetch(gPositionTexture, px, 0);
  if (p.a < 0.5) return texture(tex, uv);
  vec3 n = normalize(texelFetch(gNormalTexture, px, 0).xyz);
  vec2 q = uv * vec2(low) - 0.5;
  ivec2 t0 = ivec2(floor(q));
  vec2 f = q - vec2(t0);
  vec4 sum = vec4(0.0);
  float weights = 0.0, best = -1.0;
  vec4 bestValue = texture(tex, uv);
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      ivec2 t = clamp(t0 + ivec2(i, j), ivec2(0), low - 1);
      ivec2 s = tracedPixel(t, low, frame);
      vec4 ps = texelFetch(gPositionTexture, s, 0);
      if (ps.a < 0.5) continue;
      vec3 ns = normalize(texelFetch(gNormalTexture, s, 0).xyz);
      vec3 d = ps.xyz - p.xyz;
      float r = abs(dot(n, d)) / (0.1 * length(d) + 1e-7);
      float match = pow(max(dot(n, ns), 0.0), 8.0) * exp(-r * r);
      float bilinear = (i == 1 ? f.x : 1.0 - f.x) * (j == 1 ? f.y : 1.0 - f.y);
      vec4 v = texelFetch(tex, t, 0);
      sum += bilinear * match * v;
      weights += bilinear * match;
      if (match > best) {
        best = match;
        bestValue = v;
      }
    }
  }
  return weights > 1e-4 ? sum / weights : bestValue;
}

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(linearImage);
  if (any(greaterThanEqual(px, size))) return;
  vec2 uv = (vec2(px) + 0.5) / vec2(size);
  vec3 direct = texelFetch(directTexture, px, 0).rgb;
  vec3 emission = texelFetch(emissionTexture, px, 0).rgb;
  vec3 albedo = texelFetch(albedoTexture, px, 0).rgb;
  vec3 indirect = indirectAt(indirectDiffuseTexture, px, size, uv).rgb;
  vec3 glossy = indirectAt(glossyTexture, px, size, uv).rgb;
  float ao = mix(1.0, indirectAt(aoTexture, px, size, uv).r, uWeights.w);
  vec3 c = emission + ao * (uWeights.x * direct + uWeights.y * indirect * albedo +
                            uWeights.z * glossy);
  imageStore(linearImage, px, vec4(c, 1.0));
  imageStore(displayImage, px, vec4(srgbEncode(toneMap(c * uExposure, uToneMap)), 1.0));
}
