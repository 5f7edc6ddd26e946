// What one frame of the deferred renderer is asked to do, and the interface through which
// the cone tracer hands its results to the compositing pass (docs/rendering.md).
#pragma once

#include <glad/gl.h>
#include <glm/glm.hpp>

#include "gl/Handles.h"

namespace svo {

// Tone-mapping operators applied after exposure, before sRGB encoding.
enum class ToneMap {
  AcesFitted,  // Narkowicz's 2015 rational fit of the ACES reference rendering transform
  Reinhard,    // x / (1 + x) per channel (Reinhard et al. 2002, the simple global form)
  Clamp,       // no curve: linear values clamped to [0, 1]
};

struct ShadowSettings {
  bool enabled = true;
  int resolution = 512;             // texels per side of each shadow map (per cube face)
  int pcfRadius = 1;                // (2r+1)^2 hardware-filtered comparison taps
  float normalOffsetTexels = 1.5f;  // receiver moved along its normal by this many texels
  float slopeBias = 2.0f;           // glPolygonOffset factor while rendering the maps
  float constantBias = 2.0f;        // glPolygonOffset units
  bool operator==(const ShadowSettings&) const = default;
};

// Blend factors of the compositing pass (docs/rendering.md, "Compositing"):
//   final = emission + ao' * (direct * wDirect + indirectDiffuse * albedo * wIndirect
//                             + glossy * wGlossy),   ao' = mix(1, ao, wAo)
// then exposure (2^exposureEv), the tone map and sRGB.
struct CompositeSettings {
  float direct = 1.0f;
  float indirectDiffuse = 1.0f;
  float glossy = 1.0f;
  float ao = 1.0f;
  float exposureEv = 0.0f;
  ToneMap toneMap = ToneMap::AcesFitted;
  // Indirect inputs smaller than the frame (--indirect-scale > 1): weight the four texels
  // around a pixel by how well each one's surface (G-buffer normal and tangent plane) matches
  // the pixel's, instead of bilinear alone, so that light does not bleed across edges.
  bool edgeAwareUpsample = true;
  // Anti-alias the display image (render/Fxaa.h); the linear image is not changed.
  bool fxaa = false;
};

struct RenderSettings {
  int width = 512;
  int height = 512;
  bool ambient = true;               // the constant sky term (below)
  glm::vec3 ambientRadiance{0.03f};  // W/(m^2 sr), incident from every direction
  ShadowSettings shadows;
  CompositeSettings composite;
};

// The cone tracer's results, handed to Renderer::setIndirect. Each is a 2D texture of any
// size (sampled bilinearly at the pixel centres of the frame), or 0 for the default:
//   diffuse: rgb = indirect irradiance / pi, W/(m^2 sr); multiplied by the G-buffer albedo.
//            Default 0.
//   glossy:  rgb = reflected indirect radiance, already weighted by the specular BRDF and
//            Fresnel, W/(m^2 sr). Default 0.
//   ao:      r = ambient visibility in [0, 1] (1: unoccluded). Default 1.
// The textures stay owned by the caller and must live until Renderer::composite returns.
// They are handed over as the owner's typed handles, not as GL names: a target the cone pass
// re-creates (a resize) is the same gl::Texture with a new name, never a stale one.
struct IndirectInputs {
  const gl::Texture* diffuse = nullptr;
  const gl::Texture* glossy = nullptr;
  const gl::Texture* ao = nullptr;
};

}  // namespace svo
