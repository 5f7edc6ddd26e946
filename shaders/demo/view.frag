// The demo's views: one texture of the renderer shown over the viewport (modes below), or a
// z slice of a brick-pool 3D texture fitted into the viewport with its aspect kept.
#include "shared/bindings.h"
#include "render/tonemap.glsl"

#define VIEW_AS_IS 0        // display-ready RGBA8 (already sRGB)
#define VIEW_RADIANCE 1     // linear radiance: exposure, tone map, sRGB
#define VIEW_GREY 2         // r as grey (ambient visibility)
#define VIEW_NORMAL 3       // n * 0.5 + 0.5
#define VIEW_ALBEDO 4       // linear albedo, sRGB
#define VIEW_SLICE 5        // 3D texture slice, premultiplied colour: rgb / a
#define VIEW_SLICE_HDR 6    // 3D texture slice, premultiplied radiance: exposure, tone map
#define VIEW_SLICE_RAW 7    // 3D texture slice, rgb as stored

layout(binding = SVO_TEX_VIEW_SOURCE) uniform sampler2D source;
layout(binding = SVO_TEX_VIEW_VOLUME) uniform sampler3D volume;

uniform int mode;
uniform float exposure;  // 2^EV
uniform int toneMapOp;   // SVO_TONEMAP_*
uniform int sliceZ;
uniform vec2 viewportSize;

in vec2 uv;
out vec4 colour;

vec3 slice(out bool inside) {
  ivec3 size = textureSize(volume, 0);
  float scale = min(viewportSize.x / float(size.x), viewportSize.y / float(size.y));
  vec2 shown = vec2(size.xy) * scale;
  vec2 p = (uv * viewportSize - 0.5 * (viewportSize - shown)) / scale;
  inside = all(greaterThanEqual(p, vec2(0.0))) && all(lessThan(p, vec2(size.xy)));
  if (!inside) return vec3(0.02);
  vec4 v = texelFetch(volume, ivec3(ivec2(p), clamp(sliceZ, 0, size.z - 1)), 0);
  // Empty texels as a checkerboard of bricks (3 texels each).
  ivec2 b = ivec2(p) / 3;
  vec3 empty = ((b.x + b.y) & 1) == 0 ? vec3(0.05) : vec3(0.09);
  if (mode == VIEW_SLICE) return v.a > 1e-4 ? srgbEncode(clamp(v.rgb / v.a, 0.0, 1.0)) : empty;
  if (mode == VIEW_SLICE_HDR) return srgbEncode(toneMap(v.rgb * exposure, toneMapOp));
  return v.rgb;
}

void main() {
  if (mode >= VIEW_SLICE) {
    bool inside;
    colour = vec4(slice(inside), 1.0);
    return;
  }
  vec4 v = texture(source, uv);
  vec3 c;
  if (mode == VIEW_AS_IS) {
    c = v.rgb;
  } else if (mode == VIEW_RADIANCE) {
    c = srgbEncode(toneMap(v.rgb * exposure, toneMapOp));
  } else if (mode == VIEW_GREY) {
    c = vec3(v.r);
  } else if (mode == VIEW_NORMAL) {
    c = v.a > -1.0 && dot(v.rgb, v.rgb) > 0.0 ? v.rgb * 0.5 + 0.5 : vec3(0.0);
  } else {
    c = srgbEncode(clamp(v.rgb, 0.0, 1.0));
  }
  colour = vec4(c, 1.0);
}
