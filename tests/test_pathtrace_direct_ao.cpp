// The reference path tracer (src/reference) against closed forms: the direct light of point,
// spot and directional lights on a Lambertian plane at every pixel, and ambient occlusion
// under the renderer's definition (open plane 1, foot of a wall 1/2, under a parallel
// ceiling 1 - 2 integral mu^2 / (mu + a), occluders outside the grid cube do not count).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ReferenceTestUtil.h"
#include "reference/CameraRays.h"

using namespace svo;

namespace {

constexpr double kPi = std::numbers::pi;

// The spot factor written out again from docs/rendering.md, independently of the code.
double spotFactor(const Light& l, const glm::dvec3& p) {
  const double c =
      glm::dot(glm::normalize(glm::dvec3(l.direction)), glm::normalize(p - glm::dvec3(l.position)));
  const double c0 = std::cos(glm::radians(double(l.outerAngleDegrees)));
  const double c1 = std::cos(glm::radians(double(l.innerAngleDegrees)));
  const double t = std::clamp((c - c0) / (c1 - c0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

TEST_CASE("reference: the direct light on a Lambertian plane is rho/pi E cos at every pixel",
          "[cpu][pathtracer]") {
  const glm::vec3 albedo(0.5f, 0.6f, 0.7f);
  const float half = 5.0f;
  test::QuadSceneBuilder b;
  b.horizontal(0.0f, 0.0f, 0.0f, half, test::material(albedo));
  Light light;
  light.color = {1.0f, 0.8f, 0.6f};
  light.intensity = 2.0f;
  light.position = {0.3f, 1.0f, -0.2f};
  light.direction = glm::normalize(glm::vec3(0.2f, -1.0f, 0.1f));
  light.innerAngleDegrees = 20.0f;
  light.outerAngleDegrees = 40.0f;
  const char* names[] = {"point", "spot", "directional"};
  const LightType types[] = {LightType::Point, LightType::Spot, LightType::Directional};
  for (int t = 0; t < 3; ++t) {
    INFO(names[t] << " light");
    light.type = types[t];
    Scene scene = b.scene;
    scene.lights = {light};
    const Camera cam = test::camera({0.0f, 2.0f, 3.0f}, {0.0f, 0.0f, 0.0f}, 50.0f);
    ReferenceSettings s;
    s.width = 32;
    s.height = 24;
    s.maxSpp = 4;
    s.targetRse = 0.0;
    const ReferenceImages r = renderReference(scene, cam, s);
    const reference::CameraRays rays(cam, s.width, s.height);
    int checked = 0, inShadowOfSpot = 0;
    double worst = 0.0;
    for (int y = 0; y < s.height; ++y) {
      for (int x = 0; x < s.width; ++x) {
        const std::size_t p = std::size_t(y) * std::size_t(s.width) + std::size_t(x);
        const reference::CameraRay ray = rays.at(x, y);
        const double tPlane = -ray.origin.y / ray.direction.y;
        const glm::dvec3 q = ray.origin + tPlane * ray.direction;
        const double edge = half - std::max(std::abs(q.x), std::abs(q.z));
        if (!(tPlane > 0.0) || edge < 1e-3) {
          if (tPlane > 0.0 && edge < -1e-3) CHECK(r.direct.rgba[4 * p + 3] == 0.0f);
          continue;
        }
        REQUIRE(r.direct.rgba[4 * p + 3] == 1.0f);
        glm::dvec3 e;
        if (light.type == LightType::Directional) {
          e = glm::dvec3(light.color) * double(light.intensity) *
              std::max(0.0, -double(light.direction.y) / double(glm::length(light.direction)));
        } else {
          const glm::dvec3 d = glm::dvec3(light.position) - q;
          const double r2 = glm::dot(d, d);
          const double cosTheta = d.y / std::sqrt(r2);
          const double spot = light.type == LightType::Spot ? spotFactor(light, q) : 1.0;
          e = glm::dvec3(light.color) * double(light.intensity) * spot * cosTheta / r2;
          if (spot == 0.0) ++inShadowOfSpot;
        }
        const glm::dvec3 want = glm::dvec3(albedo) / kPi * e;
        for (int k = 0; k < 3; ++k) {
          const double got = double(r.direct.rgba[4 * p + std::size_t(k)]);
          // Float images and float ray hits: 2e-5 relative, 1e-6 absolute (the spot factor's
          // slope times a float position's rounding).
          worst = std::max(worst, std::abs(got - want[k]) / (2e-5 * want[k] + 1e-6));
        }
        // One plane and nothing else: no indirect light, nothing occludes.
        CHECK(r.indirectDiffuse.rgba[4 * p] == 0.0f);
        CHECK(r.glossy.rgba[4 * p] == 0.0f);
        CHECK(r.ao.rgba[4 * p] == 1.0f);
        CHECK(r.total.rgba[4 * p] == Approx(r.direct.rgba[4 * p]).epsilon(1e-6));
        ++checked;
      }
    }
    INFO("pixels checked " << checked << ", worst error / tolerance " << worst);
    CHECK(checked > 300);
    CHECK(worst <= 1.0);
    if (light.type == LightType::Spot) CHECK(inShadowOfSpot > 0);
    const ReferencePart* direct = r.part("direct");
    REQUIRE(direct != nullptr);
    CHECK_FALSE(direct->noisy);
    CHECK(direct->rse == 0.0);
  }
}

namespace {

// A probe straight down onto the floor y = 0 at (x, z), with AO settings.
test::PartStatistics aoAt(const Scene& scene, double x, double z, double falloff,
                          const glm::dvec3& cubeOrigin, double cubeExtent, int samples) {
  reference::TracerSettings ts;
  ts.aoFalloff = falloff;
  ts.aoOrigin = cubeOrigin;
  ts.aoExtent = cubeExtent;
  const test::Probe probe(scene, ts);
  const reference::PrimaryHit hit = probe.hit({x, 0.001, z}, {0.0, -1.0, 0.0});
  REQUIRE(hit.hit);
  return probe.estimate(hit, samples);
}

}  // namespace

TEST_CASE("reference: ambient occlusion closed forms", "[cpu][pathtracer]") {
  const Material white = test::material(glm::vec3(0.5f));
  // Occluders count inside the cube [-1, 1]^3 (side 2), up to one side (2 m) away.
  const glm::dvec3 cube(-1.0);
  const double side = 2.0;

  SECTION("an open plane: 1, exactly") {
    test::QuadSceneBuilder b;
    b.horizontal(0.0f, 0.0f, 0.0f, 50.0f, white);
    const test::PartStatistics s = aoAt(b.scene, 0.0, 0.0, 2.0, cube, side, 2000);
    CHECK(s.ao == 1.0);
  }
  SECTION("the foot of a wall without falloff: 1/2") {
    test::QuadSceneBuilder b;
    b.horizontal(0.0f, 0.0f, 0.0f, 50.0f, white);
    b.quad({0, 0, -50}, {0, 0, 50}, {0, 50, 50}, {0, 50, -50}, white);  // the wall x = 0
    // 1e-3 from the wall: the directions that miss the wall inside the cube (grazing ones)
    // have a cosine-weighted measure of order 1e-3.
    const test::PartStatistics s = aoAt(b.scene, 0.001, 0.0, 0.0, cube, side, 20000);
    INFO("AO " << s.ao << " +- " << s.aoSe);
    CHECK(std::abs(s.ao - 0.5) < 4.0 * s.aoSe + 2e-3);
  }
  SECTION("under a parallel ceiling: 1 - 2 (1/2 - a + a^2 ln((1 + a) / a)), a = k H") {
    // The ceiling at H = 0.02 m = 0.01 grid units: every upward ray with mu = cos(theta) above
    // 0.02 hits it inside the cube and within one grid unit at t = H / mu; the rest weigh
    // at most 0.02^2 = 4e-4.
    const double h = 0.02;
    test::QuadSceneBuilder b;
    b.horizontal(0.0f, 0.0f, 0.0f, 50.0f, white);
    b.horizontal(float(h), 0.0f, 0.0f, 50.0f, white);
    for (double k : {0.0, 50.0}) {
      const double a = k * h / side;
      const double occluded = a > 0.0 ? 2.0 * (0.5 - a + a * a * std::log((1.0 + a) / a)) : 1.0;
      const test::PartStatistics s = aoAt(b.scene, 0.0, 0.0, k, cube, side, 20000);
      INFO("k " << k << ": AO " << s.ao << " +- " << s.aoSe << ", expected " << 1.0 - occluded);
      CHECK(std::abs(s.ao - (1.0 - occluded)) < 4.0 * s.aoSe + 5e-4);
    }
  }
  SECTION("occluders outside the grid cube do not count") {
    test::QuadSceneBuilder b;
    b.horizontal(0.0f, 0.0f, 0.0f, 50.0f, white);
    b.horizontal(0.02f, 0.0f, 0.0f, 50.0f, white);
    // The same ceiling, but the cube ends at y = 0.01: nothing occludes.
    const test::PartStatistics s = aoAt(b.scene, 0.0, 0.0, 0.0, {-1.0, -1.99, -1.0}, side, 2000);
    CHECK(s.ao == 1.0);
  }
}
