// One light as the direct-lighting pass reads it (std140 uniform block), filled from a
// LightView (src/render/ShadowMaps.h). Light injection can use the same block.
#ifndef SVO_LIGHT_PARAMS_H
#define SVO_LIGHT_PARAMS_H
#include "shared/common.h"

#define SVO_LIGHT_POINT 0u
#define SVO_LIGHT_SPOT 1u
#define SVO_LIGHT_DIRECTIONAL 2u

SVO_NAMESPACE_BEGIN
#ifdef __cplusplus
using glm::mat4;
#endif

struct LightParams {
  mat4 viewProjection;  // spot, directional: world to the shadow map's clip space
  vec4 position;        // xyz: world position (point, spot)
  vec4 direction;       // xyz: unit direction the light travels (spot, directional)
  vec4 radiantColor;    // rgb: colour x intensity; W/sr (point, spot) or W/m^2 (directional)
  vec4 spotCos;         // x: cos(inner half-angle), y: cos(outer half-angle) (spot)
  vec4 depthRange;      // x: near, y: far of the shadow projection (point, spot)
  vec4 shadowParams;    // x: 1 / resolution, y: world size of one texel at unit distance
                        // (perspective) or in total (orthographic), z: normal offset in
                        // texels, w: PCF radius in texels ((2r+1)^2 taps)
  uint type;            // SVO_LIGHT_POINT, SVO_LIGHT_SPOT or SVO_LIGHT_DIRECTIONAL
  uint shadows;         // 1: look the shadow map up, 0: unshadowed
  uint pad0;
  uint pad1;
};

SVO_NAMESPACE_END

#ifdef __cplusplus
static_assert(sizeof(svo::shared::LightParams) == 176, "LightParams is 176 bytes in std140");
static_assert(offsetof(svo::shared::LightParams, position) == 64, "std140 offset");
static_assert(offsetof(svo::shared::LightParams, type) == 160, "std140 offset");
#endif

#endif
