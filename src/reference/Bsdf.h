// The lobes the path tracer samples at a surface point, all evaluated through the renderer's
// BRDF definition (src/render/ReferenceShading.h: (1 - F0) rho / pi + GGX D, height-
// correlated Smith V, Schlick F with f90 = clamp(50 F0, 0, 1), roughness in [0.045, 1],
// alpha = roughness^2):
//   Cosine    f = 1/pi: the lobe of the indirect-diffuse part, irradiance / pi (the
//             renderer's composite multiplies it by the albedo); sampled cosine-weighted.
//   Specular  f = D V F alone: the glossy part; sampled from GGX's distribution of visible
//             normals (Heitz 2018).
//   Full      the whole BRDF, at the path's later vertices; one-sample mixture of the two.
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "reference/Rng.h"
#include "reference/Surface.h"

namespace svo::reference {

enum class Lobe { Cosine, Specular, Full };

struct BsdfSample {
  glm::dvec3 direction{0.0};
  double pdf = 0.0;  // solid angle
};

class Bsdf {
 public:
  // `wo`: unit direction from the point towards the viewer (the previous vertex).
  Bsdf(const Shading& s, const glm::dvec3& wo, Lobe lobe);

  // f(wo, wi) of the lobe, 1/sr; 0 below the shading normal's hemisphere.
  [[nodiscard]] glm::dvec3 eval(const glm::dvec3& wi) const;
  // The solid-angle density with which sample() returns wi.
  [[nodiscard]] double pdf(const glm::dvec3& wi) const;
  [[nodiscard]] std::optional<BsdfSample> sample(Rng& rng) const;
  // False where the lobe is identically zero (Specular with F0 = 0).
  [[nodiscard]] bool active() const;
  [[nodiscard]] double cosine(const glm::dvec3& wi) const { return glm::dot(s_.normal, wi); }

 private:
  [[nodiscard]] double specularPdf(const glm::dvec3& wi) const;
  [[nodiscard]] std::optional<glm::dvec3> sampleSpecular(const glm::dvec2& u) const;

  const Shading& s_;
  glm::dvec3 wo_;
  Lobe lobe_;
  double alpha_ = 1.0;
  double specularChoice_ = 0.0;  // Full: the probability of sampling the specular lobe
};

// GGX normal distribution D(h) for alpha, given n.h.
double ggxD(double NoH, double alpha);
// Smith's masking G1 for GGX, given n.v > 0.
double ggxG1(double NoV, double alpha);

}  // namespace svo::reference
