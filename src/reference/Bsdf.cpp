#include "reference/Bsdf.h"

#include <algorithm>
#include <cmath>

#include "reference/Sampling.h"
#include "render/ReferenceShading.h"

namespace svo::reference {
namespace {

constexpr double kMinRoughness = 0.045;  // the renderer's clamp (docs/rendering.md)

double luminance(const glm::dvec3& c) {
  return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z;
}

}  // namespace

double ggxD(double NoH, double alpha) {
  if (NoH <= 0.0) return 0.0;
  const double a2 = alpha * alpha;
  const double d = NoH * NoH * (a2 - 1.0) + 1.0;
  return a2 / (kPi * d * d);
}

double ggxG1(double NoV, double alpha) {
  const double a2 = alpha * alpha;
  return 2.0 * NoV / (NoV + std::sqrt(a2 + (1.0 - a2) * NoV * NoV));
}

Bsdf::Bsdf(const Shading& s, const glm::dvec3& wo, Lobe lobe) : s_(s), wo_(wo), lobe_(lobe) {
  const double r = std::clamp(s.roughness, kMinRoughness, 1.0);
  alpha_ = r * r;
  if (lobe_ == Lobe::Full && s.f0 > 0.0) {
    // Choose the specular lobe in proportion to a rough estimate of the two lobes' shares:
    // Schlick's Fresnel at the view angle against the diffuse reflectance.
    const double f90 = std::clamp(50.0 * s.f0, 0.0, 1.0);
    const double NoV = std::clamp(glm::dot(s.normal, wo), 0.0, 1.0);
    const double fresnel = s.f0 + (f90 - s.f0) * std::pow(1.0 - NoV, 5.0);
    const double diffuse = (1.0 - s.f0) * luminance(s.albedo);
    specularChoice_ = std::clamp(fresnel / std::max(fresnel + diffuse, 1e-12), 0.1, 0.9);
    if (diffuse <= 0.0) specularChoice_ = 1.0;
  }
}

bool Bsdf::active() const {
  return lobe_ != Lobe::Specular || s_.f0 > 0.0;
}

glm::dvec3 Bsdf::eval(const glm::dvec3& wi) const {
  const double NoL = glm::dot(s_.normal, wi);
  if (NoL <= 0.0) return glm::dvec3(0.0);
  switch (lobe_) {
    case Lobe::Cosine:
      return glm::dvec3(1.0 / kPi);
    case Lobe::Specular:
      if (s_.f0 <= 0.0) return glm::dvec3(0.0);
      return referenceBrdf(s_.normal, wo_, wi, glm::dvec3(0.0), s_.f0, s_.roughness);
    case Lobe::Full:
      break;
  }
  return referenceBrdf(s_.normal, wo_, wi, s_.albedo, s_.f0, s_.roughness);
}

double Bsdf::specularPdf(const glm::dvec3& wi) const {
  const double NoV = glm::dot(s_.normal, wo_);
  if (NoV <= 0.0 || glm::dot(s_.normal, wi) <= 0.0) return 0.0;
  const glm::dvec3 h = glm::normalize(wi + wo_);
  const double NoH = glm::dot(s_.normal, h);
  // Visible normals: D_v(h) = G1(v) max(0, v.h) D(h) / n.v; reflection: / (4 v.h).
  return ggxG1(NoV, alpha_) * ggxD(NoH, alpha_) / (4.0 * NoV);
}

double Bsdf::pdf(const glm::dvec3& wi) const {
  const double NoL = glm::dot(s_.normal, wi);
  if (NoL <= 0.0) return 0.0;
  switch (lobe_) {
    case Lobe::Cosine:
      return NoL / kPi;
    case Lobe::Specular:
      return specularPdf(wi);
    case Lobe::Full:
      break;
  }
  return (1.0 - specularChoice_) * NoL / kPi +
         (specularChoice_ > 0.0 ? specularChoice_ * specularPdf(wi) : 0.0);
}

std::optional<glm::dvec3> Bsdf::sampleSpecular(const glm::dvec2& u) const {
  // Heitz 2018, "Sampling the GGX Distribution of Visible Normals", in the normal's frame.
  const Frame frame(s_.normal);
  const glm::dvec3 ve = frame.toLocal(wo_);
  if (ve.z <= 0.0) return std::nullopt;
  const glm::dvec3 vh = glm::normalize(glm::dvec3(alpha_ * ve.x, alpha_ * ve.y, ve.z));
  const double lensq = vh.x * vh.x + vh.y * vh.y;
  const glm::dvec3 t1 =
      lensq > 0.0 ? glm::dvec3(-vh.y, vh.x, 0.0) / std::sqrt(lensq) : glm::dvec3(1.0, 0.0, 0.0);
  const glm::dvec3 t2 = glm::cross(vh, t1);
  const double r = std::sqrt(u.x);
  const double phi = 2.0 * kPi * u.y;
  const double p1 = r * std::cos(phi);
  const double s = 0.5 * (1.0 + vh.z);
  const double p2 = (1.0 - s) * std::sqrt(std::max(0.0, 1.0 - p1 * p1)) + s * r * std::sin(phi);
  const glm::dvec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
  const glm::dvec3 ne =
      glm::normalize(glm::dvec3(alpha_ * nh.x, alpha_ * nh.y, std::max(0.0, nh.z)));
  const glm::dvec3 h = frame.toWorld(ne);
  const glm::dvec3 wi = 2.0 * glm::dot(wo_, h) * h - wo_;
  if (glm::dot(s_.normal, wi) <= 0.0) return std::nullopt;
  return glm::normalize(wi);
}

std::optional<BsdfSample> Bsdf::sample(Rng& rng) const {
  const glm::dvec2 u = rng.uniform2();
  std::optional<glm::dvec3> wi;
  switch (lobe_) {
    case Lobe::Cosine:
      wi = Frame(s_.normal).toWorld(cosineHemisphere(u));
      break;
    case Lobe::Specular:
      if (s_.f0 > 0.0) wi = sampleSpecular(u);
      break;
    case Lobe::Full: {
      const double choose = rng.uniform();
      wi = choose < specularChoice_ ? sampleSpecular(u)
                                    : Frame(s_.normal).toWorld(cosineHemisphere(u));
      break;
    }
  }
  if (!wi) return std::nullopt;
  const double p = pdf(*wi);
  if (!(p > 0.0)) return std::nullopt;
  return BsdfSample{*wi, p};
}

}  // namespace svo::reference
