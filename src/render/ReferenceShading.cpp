#include "render/ReferenceShading.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace svo {
namespace {

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

glm::dvec3 referenceBrdf(const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l,
                         const glm::dvec3& albedo, double f0, double roughness) {
  const double NoL = glm::dot(n, l);
  if (NoL <= 0.0) return glm::dvec3(0.0);
  const glm::dvec3 diffuse = (1.0 - f0) * albedo / std::numbers::pi;
  const double NoV = std::max(glm::dot(n, v), 1e-4);
  const glm::dvec3 h = glm::normalize(l + v);
  const double NoH = std::max(glm::dot(n, h), 0.0);
  const double VoH = std::max(glm::dot(v, h), 0.0);
  const double r = std::clamp(roughness, 0.045, 1.0);
  const double a2 = r * r * r * r;  // alpha = r^2
  const double d = NoH * NoH * (a2 - 1.0) + 1.0;
  const double D = a2 / (std::numbers::pi * d * d);
  const double lambdaV = NoL * std::sqrt(NoV * NoV * (1.0 - a2) + a2);
  const double lambdaL = NoV * std::sqrt(NoL * NoL * (1.0 - a2) + a2);
  const double V = 0.5 / std::max(lambdaV + lambdaL, 1e-7);
  const double f90 = std::clamp(50.0 * f0, 0.0, 1.0);
  const double F = f0 + (f90 - f0) * std::pow(1.0 - VoH, 5.0);
  return diffuse + glm::dvec3(D * V * F);
}

double referenceSpotFalloff(const Light& light, const glm::vec3& point) {
  if (light.type != LightType::Spot) return 1.0;
  const glm::dvec3 axis = glm::normalize(glm::dvec3(light.direction));
  const glm::dvec3 toPoint = glm::normalize(glm::dvec3(point) - glm::dvec3(light.position));
  const double cosOuter = std::cos(glm::radians(double(light.outerAngleDegrees)));
  const double cosInner =
      std::max(std::cos(glm::radians(double(light.innerAngleDegrees))), cosOuter + 1e-4);
  return smoothstep(cosOuter, cosInner, glm::dot(axis, toPoint));
}

glm::dvec3 referenceDirect(const Light& light, const SurfacePoint& s, const glm::vec3& viewer) {
  const glm::dvec3 p(s.position);
  const glm::dvec3 n = glm::normalize(glm::dvec3(s.normal));
  glm::dvec3 l;
  glm::dvec3 irradiance = glm::dvec3(light.color) * double(light.intensity);
  if (light.type == LightType::Directional) {
    l = -glm::normalize(glm::dvec3(light.direction));
  } else {
    const glm::dvec3 d = glm::dvec3(light.position) - p;
    const double dist2 = glm::dot(d, d);
    if (dist2 <= 0.0) return glm::dvec3(0.0);
    l = d / std::sqrt(dist2);
    irradiance *= referenceSpotFalloff(light, s.position) / dist2;
  }
  const double NoL = glm::dot(n, l);
  if (NoL <= 0.0) return glm::dvec3(0.0);
  const glm::dvec3 v = glm::normalize(glm::dvec3(viewer) - p);
  return referenceBrdf(n, v, l, glm::dvec3(s.albedo), s.specular, s.roughness) * irradiance * NoL;
}

}  // namespace svo
