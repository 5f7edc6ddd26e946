#include "reference/Lights.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/ReferenceShading.h"

namespace svo::reference {
namespace {

double meanComponent(const glm::dvec3& c) {
  return (c.x + c.y + c.z) / 3.0;
}

double cosOuter(const Light& l) {
  return std::cos(glm::radians(double(l.outerAngleDegrees)));
}

}  // namespace

Lights::Lights(const std::vector<Light>& lights, const std::vector<Material>& materials,
               const TriangleSoup& soup, const Bounds& sceneBounds)
    : lights_(lights), soup_(soup) {
  if (!sceneBounds.empty()) {
    sceneCentre_ = glm::dvec3(sceneBounds.center());
    sceneRadius_ = std::max(1e-6, 0.5 * double(glm::length(sceneBounds.size())) * 1.01);
  }
  std::vector<double> power;
  for (const Light& l : lights_) {
    const double radiant = meanComponent(glm::dvec3(l.color)) * double(l.intensity);
    double solid = 4.0 * kPi;
    if (l.type == LightType::Spot) solid = 2.0 * kPi * (1.0 - cosOuter(l));
    if (l.type == LightType::Directional) solid = kPi * sceneRadius_ * sceneRadius_;
    power.push_back(std::max(radiant * solid, 0.0));
  }
  power_ = Distribution(power);

  std::vector<double> weights;
  emitterPdf_.assign(soup.size(), 0.0);
  for (std::size_t t = 0; t < soup.size(); ++t) {
    if (materials.empty()) break;
    const Material& m = materials[std::min<std::size_t>(soup.materials[t], materials.size() - 1)];
    const glm::dvec3 e(m.emission);
    if (!(std::max({e.x, e.y, e.z}) > 0.0)) continue;
    const glm::dvec3 p0(soup.positions[3 * t]), p1(soup.positions[3 * t + 1]),
        p2(soup.positions[3 * t + 2]);
    const double area = 0.5 * glm::length(glm::cross(p1 - p0, p2 - p0));
    if (!(area > 0.0)) continue;
    emitterIndex_.push_back(std::uint32_t(t));
    emitterRadiance_.push_back(e);
    weights.push_back(area * meanComponent(e));
  }
  emitters_ = Distribution(weights);
  for (std::size_t i = 0; i < emitterIndex_.size(); ++i) {
    const std::size_t t = emitterIndex_[i];
    const glm::dvec3 p0(soup.positions[3 * t]), p1(soup.positions[3 * t + 1]),
        p2(soup.positions[3 * t + 2]);
    const double area = 0.5 * glm::length(glm::cross(p1 - p0, p2 - p0));
    emitterPdf_[t] = emitters_.probability(i) / area;
  }
  if (emitters_.empty()) emitterIndex_.clear();
}

Incident Lights::incident(std::size_t index, const glm::dvec3& point) const {
  const Light& l = lights_[index];
  Incident in;
  const glm::dvec3 radiant = glm::dvec3(l.color) * double(l.intensity);
  if (l.type == LightType::Directional) {
    in.direction = -glm::normalize(glm::dvec3(l.direction));
    in.distance = std::numeric_limits<double>::infinity();
    in.irradiance = radiant;
    return in;
  }
  const glm::dvec3 d = glm::dvec3(l.position) - point;
  const double dist2 = glm::dot(d, d);
  if (!(dist2 > 0.0)) return in;
  in.distance = std::sqrt(dist2);
  in.direction = d / in.distance;
  in.irradiance = radiant * (referenceSpotFalloff(l, glm::vec3(point)) / dist2);
  return in;
}

double Lights::directionPdf(std::size_t index, const glm::dvec3& direction) const {
  const Light& l = lights_[index];
  if (l.type == LightType::Point) return 1.0 / (4.0 * kPi);
  if (l.type == LightType::Spot) {
    const double c = cosOuter(l);
    const glm::dvec3 axis = glm::normalize(glm::dvec3(l.direction));
    return glm::dot(axis, direction) >= c ? 1.0 / (2.0 * kPi * (1.0 - c)) : 0.0;
  }
  return 0.0;
}

glm::dvec3 Lights::intensity(std::size_t index, const glm::dvec3& direction) const {
  const Light& l = lights_[index];
  const glm::dvec3 radiant = glm::dvec3(l.color) * double(l.intensity);
  if (l.type != LightType::Spot) return radiant;
  // The spot factor of a point one unit along `direction`.
  const glm::vec3 p = glm::vec3(glm::dvec3(l.position) + direction);
  return radiant * referenceSpotFalloff(l, p);
}

std::optional<LightRay> Lights::sampleLightRay(Rng& rng) const {
  if (power_.empty()) {
    rng.uniform();
    rng.uniform2();
    return std::nullopt;
  }
  const std::size_t index = power_.sample(rng.uniform());
  const Light& l = lights_[index];
  const double chosen = power_.probability(index);
  const glm::dvec2 u = rng.uniform2();
  LightRay ray;
  ray.light = index;
  if (l.type == LightType::Directional) {
    ray.direction = glm::normalize(glm::dvec3(l.direction));
    const Frame frame(ray.direction);
    const double r = sceneRadius_ * std::sqrt(u.x);
    const double phi = 2.0 * kPi * u.y;
    ray.origin = sceneCentre_ - 2.0 * sceneRadius_ * ray.direction +
                 frame.toWorld(glm::dvec3(r * std::cos(phi), r * std::sin(phi), 0.0));
    ray.weight =
        glm::dvec3(l.color) * double(l.intensity) * (kPi * sceneRadius_ * sceneRadius_ / chosen);
    return ray;
  }
  ray.origin = glm::dvec3(l.position);
  if (l.type == LightType::Point) {
    ray.direction = uniformSphere(u);
  } else {
    const glm::dvec3 axis = glm::normalize(glm::dvec3(l.direction));
    ray.direction = glm::normalize(Frame(axis).toWorld(uniformCone(u, cosOuter(l))));
  }
  const double pdf = directionPdf(index, ray.direction);
  if (!(pdf > 0.0)) return std::nullopt;
  ray.weight = intensity(index, ray.direction) / (chosen * pdf);
  return ray;
}

double Lights::lightVertexPdf(std::size_t index, const glm::dvec3& point,
                              const glm::dvec3& faceNormal) const {
  const Light& l = lights_[index];
  const double chosen = power_.probability(index);
  if (l.type == LightType::Directional) {
    const glm::dvec3 dir = glm::normalize(glm::dvec3(l.direction));
    return chosen * std::abs(glm::dot(faceNormal, dir)) / (kPi * sceneRadius_ * sceneRadius_);
  }
  const glm::dvec3 d = point - glm::dvec3(l.position);
  const double dist2 = glm::dot(d, d);
  if (!(dist2 > 0.0)) return 0.0;
  const glm::dvec3 dir = d / std::sqrt(dist2);
  return chosen * directionPdf(index, dir) * std::abs(glm::dot(faceNormal, dir)) / dist2;
}

std::optional<EmitterSample> Lights::sampleEmitter(Rng& rng) const {
  const double pick = rng.uniform();
  const glm::dvec2 u = rng.uniform2();
  if (emitters_.empty()) return std::nullopt;
  const std::size_t i = emitters_.sample(pick);
  const std::size_t t = emitterIndex_[i];
  const glm::dvec3 p0(soup_.positions[3 * t]), p1(soup_.positions[3 * t + 1]),
      p2(soup_.positions[3 * t + 2]);
  // Uniform on the triangle (Turk 1990): b0 = 1 - sqrt(u), b1 = v sqrt(u).
  const double su = std::sqrt(u.x);
  const double b0 = 1.0 - su, b1 = u.y * su;
  EmitterSample s;
  s.position = b0 * p0 + b1 * p1 + (1.0 - b0 - b1) * p2;
  const glm::dvec3 face = glm::cross(p1 - p0, p2 - p0);
  s.faceNormal = face / glm::length(face);
  s.radiance = emitterRadiance_[i];
  s.pdfArea = emitterPdf_[t];
  s.triangle = std::uint32_t(t);
  return s;
}

double Lights::emitterPdf(std::uint32_t triangle) const {
  return triangle < emitterPdf_.size() ? emitterPdf_[triangle] : 0.0;
}

}  // namespace svo::reference
