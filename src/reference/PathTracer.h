// One sample of every part at one pixel: the estimators of the reference path tracer.
//
// Paths are counted by their vertices after the primary hit x. "Indirect light with N
// bounces" is all light reaching x along x <- y1 <- ... <- yk with 1 <= k <= N whose last
// vertex yk either emits (Material::emission) or reflects a punctual light. So with N = 1 it
// is exactly what the renderer's radiance pool holds: emission plus the punctual lights'
// reflected light of the surfaces x sees.
//
// Each path is found by three pairs of strategies, combined by the power heuristic (MIS):
//   - emission at yk: BSDF sampling at y(k-1) hits an emitter, or next-event estimation
//     picks a point on an emissive triangle (by area x radiance) and casts a shadow ray;
//   - a punctual light reflected at yk: BSDF sampling at y(k-1) finds yk and a shadow ray
//     goes to the light, or light rays (lightVertices per sample, the light chosen by power)
//     leave the lights, land at z, and y(k-1) connects to each z with a shadow ray (z's
//     area density, times the number of light rays, makes the weights);
//   - ambient sky light (optional): BSDF sampling only.
// Later vertices sample the whole BRDF (a mixture of cosine and GGX visible-normal
// sampling); beyond the third bounce Russian roulette ends paths without bias.
#pragma once

#include <cstdint>
#include <array>
#include <optional>

#include <glm/glm.hpp>

#include "reference/Bsdf.h"
#include "reference/CameraRays.h"
#include "reference/Lights.h"
#include "reference/RayScene.h"
#include "reference/Rng.h"
#include "reference/Surface.h"

namespace svo::reference {

inline constexpr int kMaxLightVertices = 16;

enum class Strategy {
  Mis,        // both strategies, power heuristic
  BsdfOnly,   // only the path's own BSDF sampling finds the light
  LightOnly,  // only the light-side strategy (next-event estimation, light ray connection)
};

struct TracerSettings {
  int bounces = 1;
  double aoFalloff = 2.0;      // k of 1 / (1 + k t), t in grid units
  double aoMaxDistance = 1.0;  // grid units: occluders farther away do not count
  glm::dvec3 aoOrigin{0.0};    // the voxel grid's cube: occluders outside it do not count
  double aoExtent = 1.0;
  glm::dvec3 sky{0.0};    // radiance of escaping rays
  int lightVertices = 4;  // light rays per sample (1..kMaxLightVertices)
  int aoRays = 2;         // AO rays per sample: the diffuse path's first ray and more
  Strategy emitters = Strategy::Mis;
  Strategy lightPaths = Strategy::Mis;
};

struct PrimaryHit {
  bool hit = false;
  Shading surface;
  glm::dvec3 wo{0.0};      // unit, towards the camera
  glm::dvec3 direct{0.0};  // punctual lights, shadowed (deterministic)
  glm::dvec3 emission{0.0};
};

struct PartSample {
  glm::dvec3 diffuse{0.0};  // indirect irradiance / pi
  glm::dvec3 glossy{0.0};   // indirect light through the specular lobe
  double ao = 1.0;
  glm::dvec3 total{0.0};  // emission + direct + (1 - F0) albedo diffuse + glossy
};

class PathTracer {
 public:
  PathTracer(const RayScene& scene, const Surfaces& surfaces, const Lights& lights,
             const TracerSettings& settings);

  [[nodiscard]] PrimaryHit primary(const CameraRay& ray, const glm::dvec3& camera) const;
  [[nodiscard]] PartSample sample(const PrimaryHit& x, Rng& rng) const;

  // Sum over punctual lights of f E cos(theta), shadowed by ray casting.
  [[nodiscard]] glm::dvec3 direct(const Shading& s, const glm::dvec3& wo) const;

 private:
  struct LightVertex {
    SurfaceHit hit;
    LightRay ray;
  };
  // The light-path vertices of one sample: the first hits of `traced` light rays (some may
  // have missed everything).
  struct LightVertices {
    std::array<LightVertex, kMaxLightVertices> vertex;
    int count = 0;
    int traced = 0;
  };

  void traceLightVertices(Rng& rng, LightVertices& out) const;
  // The indirect light through `lobe` at x: the sum over path lengths 1..N.
  [[nodiscard]] glm::dvec3 gather(const Shading& x, const glm::dvec3& wo, Lobe lobe,
                                  const LightVertices& z, Rng& rng, double* ao) const;
  // Next events at vertex v for the vertex after it: an emitter sample and the connection.
  [[nodiscard]] glm::dvec3 nextEvents(const Shading& v, const Bsdf& bsdf, const LightVertices& z,
                                      Rng& rng) const;
  // One light vertex of `traced` per sample, connected to v (its share: 1 / traced).
  [[nodiscard]] glm::dvec3 connect(const Shading& v, const Bsdf& bsdf, const LightVertex& z,
                                   int traced) const;
  // What BSDF sampling finds at y (reached with solid-angle density `pdf` over `distance`):
  // its emission and its reflection of the punctual lights, MIS-weighted.
  [[nodiscard]] glm::dvec3 emissionFound(const Shading& y, const glm::dvec3& dir, double distance,
                                         double pdf) const;
  [[nodiscard]] glm::dvec3 punctualFound(const Shading& y, const glm::dvec3& wo, double distance,
                                         double pdf) const;
  [[nodiscard]] double aoSample(const std::optional<SurfaceHit>& hit) const;
  [[nodiscard]] bool visible(const SurfaceHit& from, const glm::dvec3& to,
                             const glm::dvec3& toFaceNormal) const;
  [[nodiscard]] bool litBy(const SurfaceHit& at, const Incident& in) const;

  const RayScene& scene_;
  const Surfaces& surfaces_;
  const Lights& lights_;
  TracerSettings settings_;
};

}  // namespace svo::reference
