// The CPU reference of the direct-lighting pass (shaders/render/brdf.glsl and
// direct_light.comp), in double precision, without shadows: what the tests compare the GPU
// pass with, pixel by pixel, on the G-buffer's own surface points.
#pragma once

#include <glm/glm.hpp>

#include "scene/Scene.h"

namespace svo {

struct SurfacePoint {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};  // unit, on the viewer's side
  glm::vec3 albedo{0.8f};
  float specular = 0.0f;   // F0
  float roughness = 1.0f;  // perceptual
};

// f(l, v) of the renderer's BRDF (1/sr): (1 - F0) albedo / pi + D_GGX V_Smith F_Schlick.
glm::dvec3 referenceBrdf(const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l,
                         const glm::dvec3& albedo, double f0, double roughness);

// The spot cone factor at `point` in [0, 1]: 1 inside the inner half-angle, 0 outside the
// outer one, smoothstep in cos(angle) between. 1 for other light types.
double referenceSpotFalloff(const Light& light, const glm::vec3& point);

// Reflected radiance towards `viewer` from one light, unshadowed: f E cos(theta) with
// E = I / d^2 (point, spot) or the directional irradiance. W/(m^2 sr).
glm::dvec3 referenceDirect(const Light& light, const SurfacePoint& s, const glm::vec3& viewer);

}  // namespace svo
