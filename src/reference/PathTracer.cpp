#include "reference/PathTracer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/ReferenceShading.h"

namespace svo::reference {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool isZero(const glm::dvec3& c) {
  return c.x == 0.0 && c.y == 0.0 && c.z == 0.0;
}

glm::dvec3 fullBrdf(const Shading& s, const glm::dvec3& wo, const glm::dvec3& wi) {
  return referenceBrdf(s.normal, wo, wi, s.albedo, s.f0, s.roughness);
}

}  // namespace

PathTracer::PathTracer(const RayScene& scene, const Surfaces& surfaces, const Lights& lights,
                       const TracerSettings& settings)
    : scene_(scene), surfaces_(surfaces), lights_(lights), settings_(settings) {}

bool PathTracer::visible(const SurfaceHit& from, const glm::dvec3& to,
                         const glm::dvec3& toFaceNormal) const {
  const glm::dvec3 origin = scene_.offset(from, to - from.position);
  const double side = glm::dot(toFaceNormal, origin - to) >= 0.0 ? 1.0 : -1.0;
  const glm::dvec3 target = to + side * scene_.epsilon(to) * toFaceNormal;
  const glm::dvec3 d = target - origin;
  const double length = glm::length(d);
  if (!(length > 0.0)) return true;
  return !scene_.occluded(origin, d / length, scene_.epsilon(origin), length);
}

bool PathTracer::litBy(const SurfaceHit& at, const Incident& in) const {
  const glm::dvec3 origin = scene_.offset(at, in.direction);
  const double far = std::isfinite(in.distance) ? in.distance - scene_.epsilon(origin) : kInfinity;
  return !scene_.occluded(origin, in.direction, scene_.epsilon(origin), far);
}

glm::dvec3 PathTracer::direct(const Shading& s, const glm::dvec3& wo) const {
  glm::dvec3 sum(0.0);
  for (std::size_t i = 0; i < lights_.punctual().size(); ++i) {
    const Incident in = lights_.incident(i, s.position);
    if (isZero(in.irradiance)) continue;
    const double cosL = glm::dot(s.normal, in.direction);
    if (cosL <= 0.0) continue;
    const glm::dvec3 f = fullBrdf(s, wo, in.direction);
    if (isZero(f) || !litBy(s.hit, in)) continue;
    sum += f * in.irradiance * cosL;
  }
  return sum;
}

PrimaryHit PathTracer::primary(const CameraRay& ray, const glm::dvec3& camera) const {
  PrimaryHit p;
  const std::optional<SurfaceHit> hit =
      scene_.intersect(ray.origin, ray.direction, 0.0, ray.length);
  if (!hit) return p;
  p.hit = true;
  // As the G-buffer turns the normal: towards the camera position.
  p.surface = surfaces_.shade(*hit, camera - hit->position);
  const glm::dvec3 toCamera = camera - hit->position;
  p.wo = glm::length(toCamera) > 0.0 ? glm::normalize(toCamera) : -ray.direction;
  p.direct = direct(p.surface, p.wo);
  p.emission = p.surface.emission;
  return p;
}

void PathTracer::traceLightVertices(Rng& rng, LightVertices& out) const {
  out.count = 0;
  out.traced = std::clamp(settings_.lightVertices, 1, kMaxLightVertices);
  for (int i = 0; i < out.traced; ++i) {
    const std::optional<LightRay> ray = lights_.sampleLightRay(rng);
    if (!ray) continue;
    const std::optional<SurfaceHit> hit =
        scene_.intersect(ray->origin, ray->direction, 0.0, kInfinity);
    if (hit) out.vertex[std::size_t(out.count++)] = LightVertex{*hit, *ray};
  }
}

glm::dvec3 PathTracer::connect(const Shading& v, const Bsdf& bsdf, const LightVertex& z,
                               int traced) const {
  const glm::dvec3 d = z.hit.position - v.position;
  const double dist2 = glm::dot(d, d);
  if (!(dist2 > 0.0)) return glm::dvec3(0.0);
  const glm::dvec3 w = d / std::sqrt(dist2);
  const double cosV = bsdf.cosine(w);
  if (cosV <= 0.0) return glm::dvec3(0.0);
  const glm::dvec3 fv = bsdf.eval(w);
  if (isZero(fv)) return glm::dvec3(0.0);
  // z seen from v, reflecting the light it came from.
  const Shading zs = surfaces_.shade(z.hit, -w);
  const Light& light = lights_.punctual()[z.ray.light];
  const glm::dvec3 toLight = light.type == LightType::Directional
                                 ? -glm::normalize(glm::dvec3(light.direction))
                                 : glm::normalize(glm::dvec3(light.position) - zs.position);
  const glm::dvec3 fz = fullBrdf(zs, -w, toLight);
  if (isZero(fz)) return glm::dvec3(0.0);
  const double cosLightShading = glm::dot(zs.normal, toLight);
  const double cosLightFace = std::abs(glm::dot(z.hit.faceNormal, toLight));
  const double cosZ = std::abs(glm::dot(z.hit.faceNormal, w));
  if (!(cosLightFace > 1e-12) || !(cosZ > 0.0)) return glm::dvec3(0.0);
  if (!visible(v.hit, z.hit.position, z.hit.faceNormal)) return glm::dvec3(0.0);
  double weight = 1.0;
  if (settings_.lightPaths == Strategy::Mis) {
    // `traced` samples of the light strategy against one of the BSDF's.
    const double pLight =
        traced * lights_.lightVertexPdf(z.ray.light, z.hit.position, z.hit.faceNormal);
    const double pBsdf = bsdf.pdf(w) * cosZ / dist2;
    weight = powerHeuristic(pLight, pBsdf);
  }
  return fv * cosV * (cosZ / dist2) * fz * z.ray.weight * (cosLightShading / cosLightFace) *
         (weight / traced);
}

glm::dvec3 PathTracer::nextEvents(const Shading& v, const Bsdf& bsdf, const LightVertices& z,
                                  Rng& rng) const {
  glm::dvec3 sum(0.0);
  if (settings_.emitters != Strategy::BsdfOnly && lights_.hasEmitters()) {
    const std::optional<EmitterSample> e = lights_.sampleEmitter(rng);
    if (e) {
      const glm::dvec3 d = e->position - v.position;
      const double dist2 = glm::dot(d, d);
      const glm::dvec3 w = d / std::sqrt(dist2);
      const double cosV = bsdf.cosine(w);
      const double cosE = std::abs(glm::dot(e->faceNormal, w));
      if (dist2 > 0.0 && cosV > 0.0 && cosE > 1e-12) {
        const glm::dvec3 f = bsdf.eval(w);
        if (!isZero(f) && visible(v.hit, e->position, e->faceNormal)) {
          const double pLight = e->pdfArea * dist2 / cosE;
          const double weight =
              settings_.emitters == Strategy::Mis ? powerHeuristic(pLight, bsdf.pdf(w)) : 1.0;
          sum += f * cosV * e->radiance * (weight / pLight);
        }
      }
    }
  }
  if (settings_.lightPaths != Strategy::BsdfOnly) {
    for (int i = 0; i < z.count; ++i) sum += connect(v, bsdf, z.vertex[std::size_t(i)], z.traced);
  }
  return sum;
}

glm::dvec3 PathTracer::emissionFound(const Shading& y, const glm::dvec3& dir, double distance,
                                     double pdf) const {
  if (isZero(y.emission)) return glm::dvec3(0.0);
  const double pArea = lights_.emitterPdf(y.triangle);
  if (pArea <= 0.0) return y.emission;  // no other strategy finds it
  if (settings_.emitters == Strategy::LightOnly) return glm::dvec3(0.0);
  if (settings_.emitters == Strategy::BsdfOnly) return y.emission;
  const double cosE = std::abs(glm::dot(y.hit.faceNormal, dir));
  if (!(cosE > 1e-12) || !(distance > 0.0)) return glm::dvec3(0.0);
  const double pLight = pArea * distance * distance / cosE;
  return y.emission * powerHeuristic(pdf, pLight);
}

glm::dvec3 PathTracer::punctualFound(const Shading& y, const glm::dvec3& wo, double distance,
                                     double pdf) const {
  if (settings_.lightPaths == Strategy::LightOnly) return glm::dvec3(0.0);
  glm::dvec3 sum(0.0);
  if (!(distance > 0.0)) return sum;  // no area density to weigh it with
  const double cosY = std::abs(glm::dot(y.hit.faceNormal, wo));
  for (std::size_t i = 0; i < lights_.punctual().size(); ++i) {
    const Incident in = lights_.incident(i, y.position);
    if (isZero(in.irradiance)) continue;
    const double cosL = glm::dot(y.normal, in.direction);
    if (cosL <= 0.0) continue;
    const glm::dvec3 f = fullBrdf(y, wo, in.direction);
    if (isZero(f) || !litBy(y.hit, in)) continue;
    double weight = 1.0;
    if (settings_.lightPaths == Strategy::Mis) {
      const double pBsdf = pdf * cosY / (distance * distance);
      const double pLight = std::clamp(settings_.lightVertices, 1, kMaxLightVertices) *
                            lights_.lightVertexPdf(i, y.position, y.hit.faceNormal);
      weight = powerHeuristic(pBsdf, pLight);
    }
    sum += f * in.irradiance * cosL * weight;
  }
  return sum;
}

double PathTracer::aoSample(const std::optional<SurfaceHit>& hit) const {
  if (!hit) return 1.0;
  const glm::dvec3 g = (hit->position - settings_.aoOrigin) / settings_.aoExtent;
  const bool inside =
      g.x >= 0.0 && g.y >= 0.0 && g.z >= 0.0 && g.x <= 1.0 && g.y <= 1.0 && g.z <= 1.0;
  const double t = hit->distance / settings_.aoExtent;
  if (!inside || t > settings_.aoMaxDistance) return 1.0;
  return 1.0 - 1.0 / (1.0 + settings_.aoFalloff * t);
}

glm::dvec3 PathTracer::gather(const Shading& x, const glm::dvec3& wo, Lobe lobe,
                              const LightVertices& z, Rng& rng, double* ao) const {
  glm::dvec3 sum(0.0);
  const Bsdf first(x, wo, lobe);
  if (!first.active()) return sum;
  sum += nextEvents(x, first, z, rng);
  const std::optional<BsdfSample> s = first.sample(rng);
  if (!s) return sum;
  glm::dvec3 beta = first.eval(s->direction) * (first.cosine(s->direction) / s->pdf);
  double pdf = s->pdf;
  SurfaceHit from = x.hit;
  glm::dvec3 dir = s->direction;
  for (int k = 1; k <= settings_.bounces; ++k) {
    // Past epsilon as well as off the surface: at an edge the offset point can lie in the
    // neighbouring face's plane, which a ray from it would hit at distance 0.
    const glm::dvec3 origin = scene_.offset(from, dir);
    const std::optional<SurfaceHit> hit =
        scene_.intersect(origin, dir, scene_.epsilon(origin), kInfinity);
    if (ao != nullptr && k == 1) *ao = aoSample(hit);
    if (!hit) {
      sum += beta * settings_.sky;
      break;
    }
    const Shading y = surfaces_.shade(*hit, -dir);
    sum += beta *
           (emissionFound(y, dir, hit->distance, pdf) + punctualFound(y, -dir, hit->distance, pdf));
    if (k == settings_.bounces) break;
    const Bsdf bsdf(y, -dir, Lobe::Full);
    sum += beta * nextEvents(y, bsdf, z, rng);
    const std::optional<BsdfSample> next = bsdf.sample(rng);
    if (!next) break;
    beta *= bsdf.eval(next->direction) * (bsdf.cosine(next->direction) / next->pdf);
    if (k >= 3) {
      const double survive = std::min(0.95, std::max({beta.x, beta.y, beta.z}));
      if (!(rng.uniform() < survive)) break;
      beta /= survive;
    }
    pdf = next->pdf;
    from = *hit;
    dir = next->direction;
  }
  return sum;
}

PartSample PathTracer::sample(const PrimaryHit& x, Rng& rng) const {
  PartSample out;
  if (!x.hit) {
    out.total = settings_.sky;
    return out;
  }
  LightVertices z;
  if (settings_.lightPaths != Strategy::BsdfOnly && lights_.hasPunctual()) {
    traceLightVertices(rng, z);
  }
  out.diffuse = gather(x.surface, x.wo, Lobe::Cosine, z, rng, &out.ao);
  if (settings_.aoRays > 1) {
    // More cosine-weighted rays for AO alone: it is cheap next to a path.
    const Frame frame(x.surface.normal);
    double sum = out.ao;
    for (int i = 1; i < settings_.aoRays; ++i) {
      const glm::dvec3 d = frame.toWorld(cosineHemisphere(rng.uniform2()));
      const glm::dvec3 origin = scene_.offset(x.surface.hit, d);
      sum += aoSample(scene_.intersect(origin, d, scene_.epsilon(origin), kInfinity));
    }
    out.ao = sum / settings_.aoRays;
  }
  out.glossy = gather(x.surface, x.wo, Lobe::Specular, z, rng, nullptr);
  out.total =
      x.emission + x.direct + (1.0 - x.surface.f0) * x.surface.albedo * out.diffuse + out.glossy;
  return out;
}

}  // namespace svo::reference
