// The CPU side of exposure, tone mapping and sRGB (shaders/render/tonemap.glsl): the
// reference the compositing pass is tested against, and what turns the linear part images
// into PNGs.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "render/RenderSettings.h"

namespace svo {

// Narkowicz 2015: x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), clamped to [0, 1].
inline float toneMapAcesFitted(float x) {
  const double d = double(std::max(x, 0.0f));
  const double y = (d * (2.51 * d + 0.03)) / (d * (2.43 * d + 0.59) + 0.14);
  return float(std::clamp(y, 0.0, 1.0));
}

inline float toneMap(float x, ToneMap op) {
  x = std::max(x, 0.0f);
  switch (op) {
    case ToneMap::AcesFitted:
      return toneMapAcesFitted(x);
    case ToneMap::Reinhard:
      return x / (1.0f + x);
    case ToneMap::Clamp:
      break;
  }
  return std::min(x, 1.0f);
}

// IEC 61966-2-1: 12.92 c below 0.0031308, 1.055 c^(1/2.4) - 0.055 above.
inline float srgbEncode(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : float(1.055 * std::pow(double(c), 1.0 / 2.4) - 0.055);
}

inline float srgbDecode(float s) {
  s = std::clamp(s, 0.0f, 1.0f);
  return s <= 0.04045f ? s / 12.92f : float(std::pow((double(s) + 0.055) / 1.055, 2.4));
}

inline std::uint8_t toUnorm8(float v) {
  return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

// Linear radiance to the 8-bit display value: exposure 2^ev, tone map, sRGB.
inline std::uint8_t displayValue(float linear, float exposureEv, ToneMap op) {
  return toUnorm8(srgbEncode(toneMap(linear * std::exp2(exposureEv), op)));
}

}  // namespace svo
