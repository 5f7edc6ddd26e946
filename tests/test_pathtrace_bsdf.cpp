// The lobes of the reference path tracer (src/reference/Bsdf.h) against quadrature: the
// estimate f cos / pdf of each lobe's own samples integrates its BRDF, pdf() is the density
// sample() draws from (its integral is the fraction of samples that succeed), and the glossy
// part in a furnace of uniform emission is Le times the specular lobe's directional albedo.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "ReferenceTestUtil.h"
#include "reference/Bsdf.h"

using namespace svo;

namespace {

constexpr double kPi = std::numbers::pi;

reference::Shading surface(double f0, double roughness) {
  reference::Shading s;
  s.normal = {0.0, 0.0, 1.0};
  s.faceNormal = s.normal;
  s.albedo = {0.5, 0.4, 0.3};
  s.f0 = f0;
  s.roughness = roughness;
  return s;
}

glm::dvec3 viewAt(double degrees) {
  const double t = glm::radians(degrees);
  return {std::sin(t), 0.0, std::cos(t)};
}

struct Quadrature {
  glm::dvec3 integral{0.0};  // of f cos over the hemisphere
  double pdfIntegral = 0.0;
};

// Midpoint rule in (mu = cos theta, phi): d omega = d mu d phi.
Quadrature integrate(const reference::Bsdf& bsdf, int n) {
  Quadrature q;
  const double dmu = 1.0 / n, dphi = 2.0 * kPi / n;
  for (int i = 0; i < n; ++i) {
    const double mu = (i + 0.5) * dmu;
    const double s = std::sqrt(1.0 - mu * mu);
    for (int j = 0; j < n; ++j) {
      const double phi = (j + 0.5) * dphi;
      const glm::dvec3 wi(s * std::cos(phi), s * std::sin(phi), mu);
      q.integral += bsdf.eval(wi) * mu * (dmu * dphi);
      q.pdfIntegral += bsdf.pdf(wi) * dmu * dphi;
    }
  }
  return q;
}

}  // namespace

TEST_CASE("reference: each lobe's samples integrate its BRDF", "[cpu][pathtracer]") {
  struct Case {
    double f0, roughness, viewDegrees;
  };
  const Case cases[] = {{0.5, 0.5, 30.0}, {0.04, 0.8, 70.0}, {0.9, 1.0, 0.0}, {0.2, 0.35, 50.0}};
  for (const Case& c : cases) {
    const reference::Shading s = surface(c.f0, c.roughness);
    const glm::dvec3 wo = viewAt(c.viewDegrees);
    for (reference::Lobe lobe :
         {reference::Lobe::Cosine, reference::Lobe::Specular, reference::Lobe::Full}) {
      const reference::Bsdf bsdf(s, wo, lobe);
      const Quadrature q = integrate(bsdf, 800);
      const int n = 200000;
      glm::dvec3 sum(0.0), sum2(0.0);
      int succeeded = 0, pdfMismatch = 0;
      for (int i = 0; i < n; ++i) {
        reference::Rng rng(3, std::uint64_t(lobe == reference::Lobe::Full), std::uint64_t(i));
        const std::optional<reference::BsdfSample> b = bsdf.sample(rng);
        if (!b) continue;
        ++succeeded;
        if (std::abs(b->pdf - bsdf.pdf(b->direction)) > 1e-9 * b->pdf) ++pdfMismatch;
        const glm::dvec3 v = bsdf.eval(b->direction) * bsdf.cosine(b->direction) / b->pdf;
        sum += v;
        sum2 += v * v;
      }
      const glm::dvec3 mean = sum / double(n);
      const glm::dvec3 se =
          glm::sqrt(glm::max(sum2 / double(n) - mean * mean, glm::dvec3(0.0)) / double(n));
      const double fraction = double(succeeded) / n;
      const double fractionSe = std::sqrt(fraction * (1.0 - fraction) / n);
      INFO("F0 " << c.f0 << ", roughness " << c.roughness << ", view " << c.viewDegrees
                 << " deg, lobe " << int(lobe) << ": sampled " << mean.x << " +- " << se.x
                 << ", quadrature " << q.integral.x << "; pdf integral " << q.pdfIntegral
                 << ", samples kept " << fraction);
      CHECK(pdfMismatch == 0);
      for (int k = 0; k < 3; ++k) {
        CHECK(std::abs(mean[k] - q.integral[k]) < 4.0 * se[k] + 2e-3 * q.integral[k] + 1e-9);
      }
      CHECK(std::abs(fraction - q.pdfIntegral) < 4.0 * fractionSe + 2e-3);
      if (lobe == reference::Lobe::Cosine) CHECK(mean.x == Approx(1.0).epsilon(1e-12));
    }
  }
}

TEST_CASE("reference: a glossy floor in a furnace reflects Le times the lobe's albedo",
          "[cpu][pathtracer]") {
  const double le = 1.5, f0 = 0.5, roughness = 0.5, view = 60.0;
  test::QuadSceneBuilder b;
  // Walls of albedo 0: only emission arrives, from every direction; the floor is glossy.
  test::room(b, glm::vec3(-1.0f), glm::vec3(1.0f),
             test::material(glm::vec3(0.0f), glm::vec3(float(le))));
  b.horizontal(-0.5f, 0.0f, 0.0f, 0.9f,
               test::material(glm::vec3(0.0f), glm::vec3(float(le)), float(f0), float(roughness)));
  reference::TracerSettings ts;
  const test::Probe probe(b.scene, ts);
  const glm::dvec3 wo = viewAt(view);  // in the floor's frame: z is up
  const glm::dvec3 toViewer(wo.x, wo.z, wo.y);
  const reference::PrimaryHit x = probe.hit(glm::dvec3(0.0, -0.5, 0.0) + 0.3 * toViewer, -toViewer);
  REQUIRE(x.hit);
  REQUIRE(x.surface.position.y == Approx(-0.5));
  const test::PartStatistics s = probe.estimate(x, 20000);

  const reference::Shading flat = surface(f0, roughness);
  const Quadrature q = integrate(reference::Bsdf(flat, wo, reference::Lobe::Specular), 1500);
  const double want = le * q.integral.x;
  INFO("glossy " << s.glossy.x << " +- " << s.glossySe.x << ", expected " << want);
  CHECK(std::abs(s.glossy.x - want) < 4.0 * s.glossySe.x + 2e-3 * want);
  CHECK(s.glossy.x > 0.1);
  CHECK(std::abs(s.diffuse.x - le) < 4.0 * s.diffuseSe.x + 1e-9);
  // Total: the floor's own emission, no direct light, albedo 0, plus the glossy light.
  CHECK(std::abs(s.total.x - (le + s.glossy.x)) < 1e-9);
}
