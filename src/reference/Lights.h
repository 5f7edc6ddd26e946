// The light sources of the reference path tracer, in the renderer's units
// (docs/rendering.md): punctual lights (point and spot: radiant intensity I x colour in W/sr,
// the spot factor smoothstep(cos outer, cos inner, cos theta); directional: irradiance at
// normal incidence, W/m^2) and emissive triangles (Material::emission, radiance, emitted on
// both sides as the renderer's radiance pool treats it).
//
// Three ways to sample them:
//   - incident(): the irradiance a punctual light gives a point (next-event estimation);
//   - sampleLightRay(): a ray leaving a punctual light, chosen by power, whose first hit is
//     a light-path vertex that eye paths connect to (the light's one-bounce light);
//   - sampleEmitter(): a point on an emissive triangle, chosen by area x emitted radiance.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "reference/Rng.h"
#include "reference/Sampling.h"
#include "scene/Scene.h"
#include "scene/TriangleSoup.h"

namespace svo::reference {

struct Incident {
  glm::dvec3 direction{0.0};   // unit, from the point towards the light
  double distance = 0.0;       // to the light; infinite for a directional light
  glm::dvec3 irradiance{0.0};  // at normal incidence: I spot / d^2, or E
};

struct LightRay {
  std::size_t light = 0;
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0};
  // I(direction) / (P(light) pdf(direction)) for point and spot lights, E pi R^2 / P(light)
  // for a directional light (R: the radius of the disk its rays start from): what a light
  // vertex's reflected light is multiplied by, with cos(light side) / |cos(geometric)|.
  glm::dvec3 weight{0.0};
};

struct EmitterSample {
  glm::dvec3 position{0.0};
  glm::dvec3 faceNormal{0.0};
  glm::dvec3 radiance{0.0};
  double pdfArea = 0.0;  // per unit area, choice of the triangle included
  std::uint32_t triangle = 0;
};

class Lights {
 public:
  Lights(const std::vector<Light>& lights, const std::vector<Material>& materials,
         const TriangleSoup& soup, const Bounds& sceneBounds);

  [[nodiscard]] const std::vector<Light>& punctual() const { return lights_; }
  [[nodiscard]] Incident incident(std::size_t light, const glm::dvec3& point) const;

  [[nodiscard]] bool hasPunctual() const { return !power_.empty(); }
  [[nodiscard]] std::optional<LightRay> sampleLightRay(Rng& rng) const;
  // The area density with which a light-path vertex lands at `point` (face normal
  // `faceNormal`) when it comes from `light`: P(light) pdf(direction) |cos| / d^2 for point
  // and spot lights, P(light) |cos| / (pi R^2) for a directional one.
  [[nodiscard]] double lightVertexPdf(std::size_t light, const glm::dvec3& point,
                                      const glm::dvec3& faceNormal) const;

  [[nodiscard]] bool hasEmitters() const { return !emitters_.empty(); }
  [[nodiscard]] std::optional<EmitterSample> sampleEmitter(Rng& rng) const;
  // The area density of sampleEmitter() on `triangle` (0 where it does not emit).
  [[nodiscard]] double emitterPdf(std::uint32_t triangle) const;
  [[nodiscard]] std::size_t emitterTriangles() const { return emitterIndex_.size(); }

 private:
  [[nodiscard]] double directionPdf(std::size_t light, const glm::dvec3& direction) const;
  [[nodiscard]] glm::dvec3 intensity(std::size_t light, const glm::dvec3& direction) const;

  std::vector<Light> lights_;
  Distribution power_;  // punctual lights by emitted power
  glm::dvec3 sceneCentre_{0.0};
  double sceneRadius_ = 1.0;  // directional lights' disk radius

  const TriangleSoup& soup_;
  std::vector<std::uint32_t> emitterIndex_;  // emissive triangles
  std::vector<glm::dvec3> emitterRadiance_;
  Distribution emitters_;           // by area x luminance-ish power
  std::vector<double> emitterPdf_;  // per soup triangle: P(triangle) / area
};

}  // namespace svo::reference
