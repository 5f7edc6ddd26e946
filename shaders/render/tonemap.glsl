// Exposure, tone mapping and sRGB encoding of the compositing pass. The C++ reference is
// src/render/ToneMap.h; the operator numbers are SVO_TONEMAP_* below (ToneMap in C++).
#ifndef SVO_RENDER_TONEMAP_GLSL
#define SVO_RENDER_TONEMAP_GLSL

#define SVO_TONEMAP_ACES_FITTED 0
#define SVO_TONEMAP_REINHARD 1
#define SVO_TONEMAP_CLAMP 2

// Narkowicz 2015, "ACES Filmic Tone Mapping Curve": a rational fit of the ACES RRT + ODT.
vec3 toneMapAcesFitted(vec3 x) {
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

vec3 toneMap(vec3 x, int op) {
  x = max(x, vec3(0.0));
  if (op == SVO_TONEMAP_ACES_FITTED) return toneMapAcesFitted(x);
  if (op == SVO_TONEMAP_REINHARD) return x / (1.0 + x);
  return clamp(x, 0.0, 1.0);
}

// IEC 61966-2-1 sRGB encoding of linear values in [0, 1].
vec3 srgbEncode(vec3 c) {
  vec3 lo = 12.92 * c;
  vec3 hi = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
  return mix(hi, lo, lessThanEqual(c, vec3(0.0031308)));
}

#endif
