// Helpers of the reference path tracer's tests: a probe that traces single primary rays and
// averages many samples of every part at that point (mean and standard error), small scenes
// (a room of inward quads, a floor, a sphere), and image statistics against an expectation.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "RenderTestUtil.h"
#include "reference/PathTracer.h"
#include "reference/ReferenceRenderer.h"
#include "scene/TriangleSoup.h"

namespace svo::test {

struct PartStatistics {
  glm::dvec3 diffuse{0.0}, glossy{0.0}, total{0.0};
  double ao = 0.0;
  glm::dvec3 diffuseSe{0.0}, glossySe{0.0}, totalSe{0.0};  // standard errors of the means
  double aoSe = 0.0;
};

class Probe {
 public:
  Probe(const Scene& scene, const reference::TracerSettings& settings)
      : rays_(flatten(scene)),
        surfaces_(scene),
        lights_(scene.lights, scene.materials, rays_.soup(), rays_.bounds()),
        tracer_(rays_, surfaces_, lights_, settings) {}

  // The primary hit of a ray from `origin` along `direction` (seen from `origin`).
  [[nodiscard]] reference::PrimaryHit hit(const glm::dvec3& origin,
                                          const glm::dvec3& direction) const {
    reference::CameraRay ray;
    ray.origin = origin;
    ray.direction = glm::normalize(direction);
    ray.length = 1e30;
    return tracer_.primary(ray, origin);
  }

  [[nodiscard]] PartStatistics estimate(const reference::PrimaryHit& x, int samples,
                                        std::uint64_t seed = 7) const {
    PartStatistics s;
    glm::dvec3 d2(0.0), g2(0.0), t2(0.0);
    double a2 = 0.0;
    for (int i = 0; i < samples; ++i) {
      reference::Rng rng(seed, 0, std::uint64_t(i));
      const reference::PartSample v = tracer_.sample(x, rng);
      s.diffuse += v.diffuse;
      s.glossy += v.glossy;
      s.total += v.total;
      s.ao += v.ao;
      d2 += v.diffuse * v.diffuse;
      g2 += v.glossy * v.glossy;
      t2 += v.total * v.total;
      a2 += v.ao * v.ao;
    }
    const double n = double(samples);
    s.diffuse /= n;
    s.glossy /= n;
    s.total /= n;
    s.ao /= n;
    auto se = [n](const glm::dvec3& sum2, const glm::dvec3& mean) {
      return glm::sqrt(glm::max(sum2 / n - mean * mean, glm::dvec3(0.0)) / (n - 1.0));
    };
    s.diffuseSe = se(d2, s.diffuse);
    s.glossySe = se(g2, s.glossy);
    s.totalSe = se(t2, s.total);
    s.aoSe = std::sqrt(std::max(a2 / n - s.ao * s.ao, 0.0) / (n - 1.0));
    return s;
  }

  [[nodiscard]] const reference::PathTracer& tracer() const { return tracer_; }

 private:
  reference::RayScene rays_;
  reference::Surfaces surfaces_;
  reference::Lights lights_;
  reference::PathTracer tracer_;
};

inline Material material(const glm::vec3& albedo, const glm::vec3& emission = glm::vec3(0.0f),
                         float specular = 0.0f, float roughness = 1.0f) {
  Material m;
  m.albedo = albedo;
  m.emission = emission;
  m.specular = specular;
  m.roughness = roughness;
  return m;
}

// The six inner faces of the box [lo, hi], one material.
inline QuadSceneBuilder& room(QuadSceneBuilder& b, const glm::vec3& lo, const glm::vec3& hi,
                              const Material& m) {
  const glm::vec3 p[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z},
                          {lo.x, hi.y, lo.z}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z},
                          {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  b.quad(p[0], p[1], p[2], p[3], m);  // z = lo, facing +z
  b.quad(p[5], p[4], p[7], p[6], m);  // z = hi
  b.quad(p[4], p[0], p[3], p[7], m);  // x = lo
  b.quad(p[1], p[5], p[6], p[2], m);  // x = hi
  b.quad(p[4], p[5], p[1], p[0], m);  // y = lo
  b.quad(p[3], p[2], p[6], p[7], m);  // y = hi
  return b;
}

inline Camera camera(const glm::vec3& position, const glm::vec3& target, float fov) {
  Camera c;
  c.position = position;
  c.target = target;
  c.fovYDegrees = fov;
  c.nearPlane = 0.001f;
  c.farPlane = 100.0f;
  return c;
}

// The channel average of pixel p of an image.
inline double grey(const ImageF& image, std::size_t p) {
  return (double(image.rgba[4 * p]) + image.rgba[4 * p + 1] + image.rgba[4 * p + 2]) / 3.0;
}

// Over the hit pixels of a part and its standard-error image, against `expected(p)` (grey;
// negative skips the pixel): the mean deviation, its standard error, and the largest
// deviation of one pixel in its own standard errors.
struct ImageCheck {
  std::size_t pixels = 0;
  double meanDeviation = 0.0;
  double meanExpected = 0.0;
  double meanSe = 0.0;
  double worstSigmas = 0.0;
};

template <class Expected>
ImageCheck checkImage(const ImageF& part, const ImageF& error, Expected&& expected) {
  ImageCheck c;
  double se2 = 0.0;
  for (std::size_t p = 0; p < part.rgba.size() / 4; ++p) {
    if (part.rgba[4 * p + 3] == 0.0f) continue;
    const double want = expected(p);
    if (!(want >= 0.0)) continue;  // the expectation skips this pixel (negative or NaN)
    ++c.pixels;
    const double got = grey(part, p);
    const double se = double(error.rgba[4 * p]);
    c.meanDeviation += got - want;
    c.meanExpected += want;
    se2 += se * se;
    c.worstSigmas = std::max(c.worstSigmas, std::abs(got - want) / std::max(se, 1e-12));
  }
  if (c.pixels == 0) return c;
  c.meanDeviation /= double(c.pixels);
  c.meanExpected /= double(c.pixels);
  c.meanSe = std::sqrt(se2) / double(c.pixels);
  return c;
}

}  // namespace svo::test
