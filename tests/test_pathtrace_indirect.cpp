// The reference path tracer's indirect light against closed forms, each strategy on its own
// and combined by MIS (so that nothing is counted twice or missed):
//   - a closed box of uniform emission Le and albedo rho: N bounces give Le sum_{k<N} rho^k
//     at every point, and the total tends to Le / (1 - rho);
//   - an emissive square over a floor: one bounce is the polygon's irradiance / pi
//     (Lambert's formula);
//   - a point light inside a closed sphere: one bounce is rho E / pi at every point, since an
//     enclosure of uniform radiance L gives irradiance pi L;
//   - spot and directional lights, glossy walls: the strategies agree with each other.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "GlTestContext.h"
#include "ReferenceTestUtil.h"
#include "TestMeshes.h"
#include "reference/CameraRays.h"

using namespace svo;

namespace {

constexpr double kPi = std::numbers::pi;

ReferenceSettings smallRun(int size, int spp, int bounces) {
  ReferenceSettings s;
  s.width = size;
  s.height = size;
  s.maxSpp = spp;
  s.targetRse = 0.0;
  s.bounces = bounces;
  return s;
}

const char* strategyName(ReferenceStrategy s) {
  return s == ReferenceStrategy::Mis        ? "MIS"
         : s == ReferenceStrategy::BsdfOnly ? "BSDF only"
                                            : "light only";
}

// Mean and standard error of a part over its hit pixels.
test::ImageCheck meanOf(const ImageF& part, const ImageF& error) {
  return test::checkImage(part, error, [](std::size_t) { return 0.0; });
}

}  // namespace

TEST_CASE("reference: a closed box of uniform emission and albedo", "[cpu][pathtracer]") {
  const glm::vec3 le(1.0f, 0.5f, 0.25f);
  const double rho = 0.5;
  const double leGrey = (1.0 + 0.5 + 0.25) / 3.0;
  test::QuadSceneBuilder b;
  test::room(b, glm::vec3(0.0f), glm::vec3(1.0f), test::material(glm::vec3(float(rho)), le));
  const Camera cam = test::camera({0.5f, 0.5f, 0.3f}, {0.5f, 0.4f, 1.0f}, 80.0f);

  SECTION("N bounces of indirect irradiance / pi: Le sum_{k<N} rho^k, every strategy") {
    for (int bounces : {1, 3}) {
      for (ReferenceStrategy st :
           {ReferenceStrategy::Mis, ReferenceStrategy::BsdfOnly, ReferenceStrategy::LightOnly}) {
        ReferenceSettings s = smallRun(16, 128, bounces);
        s.emitterSampling = st;
        const ReferenceImages r = renderReference(b.scene, cam, s);
        double sum = 0.0;
        for (int k = 0; k < bounces; ++k) sum += std::pow(rho, k);
        const double want = leGrey * sum;
        const test::ImageCheck c = test::checkImage(r.indirectDiffuse, r.indirectDiffuseError,
                                                    [&](std::size_t) { return want; });
        INFO(bounces << " bounces, " << strategyName(st) << ": mean deviation " << c.meanDeviation
                     << " +- " << c.meanSe << " of " << want << ", worst pixel " << c.worstSigmas
                     << " sigma");
        CHECK(c.pixels == 256);
        CHECK(std::abs(c.meanDeviation) < 4.0 * c.meanSe + 1e-6 * want);
        // Next-event estimation alone has unbounded variance near the box's edges (1/d^2 of
        // points on the adjacent wall): its per-pixel errors are not Gaussian, so only its
        // mean is held to the standard error.
        if (st != ReferenceStrategy::LightOnly) CHECK(c.worstSigmas < 5.5);
        if (bounces == 1 && st == ReferenceStrategy::BsdfOnly) {
          // Every cosine-sampled ray sees Le: no noise at all.
          CHECK(std::abs(c.meanDeviation) < 1e-6);
          CHECK(c.meanSe < 1e-6);
        }
        // The colour is Le's at every sample: grey walls.
        const glm::vec4 px = r.indirectDiffuse.at(7, 9);
        CHECK(px.x / px.y == Approx(2.0).epsilon(1e-4));
        CHECK(px.y / px.z == Approx(2.0).epsilon(1e-4));
      }
    }
  }
  SECTION("the total tends to Le / (1 - rho) with many bounces") {
    const ReferenceImages r = renderReference(b.scene, cam, smallRun(16, 128, 64));
    double want = 0.0;
    for (int k = 0; k <= 64; ++k) want += leGrey * std::pow(rho, k);
    const test::ImageCheck c =
        test::checkImage(r.total, r.totalError, [&](std::size_t) { return want; });
    INFO("total " << c.meanDeviation + want << " +- " << c.meanSe << ", expected " << want
                  << " (Le / (1 - rho) = " << leGrey / (1.0 - rho) << ")");
    CHECK(std::abs(c.meanDeviation) < 4.0 * c.meanSe + 1e-6);
    // Russian roulette makes the per-sample values skewed (rare long paths weigh 1/q more):
    // 128 samples' variance estimate is rougher, so a wider per-pixel bound.
    CHECK(c.worstSigmas < 7.0);
    CHECK(want == Approx(leGrey / (1.0 - rho)).epsilon(1e-12));
  }
}

namespace {

// Lambert's formula: irradiance / pi at q (normal n) from a convex polygon of radiance le,
// (le / 2 pi) |sum_i angle_i n . normalize(v_i x v_i+1)|.
double polygonIrradianceOverPi(const std::vector<glm::dvec3>& corners, const glm::dvec3& q,
                               const glm::dvec3& n, double le) {
  double sum = 0.0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const glm::dvec3 a = glm::normalize(corners[i] - q);
    const glm::dvec3 c = glm::normalize(corners[(i + 1) % corners.size()] - q);
    const double angle = std::acos(std::clamp(glm::dot(a, c), -1.0, 1.0));
    sum += angle * glm::dot(n, glm::normalize(glm::cross(a, c)));
  }
  return le / (2.0 * kPi) * std::abs(sum);
}

}  // namespace

TEST_CASE("reference: an emissive square over a floor gives the polygon's irradiance",
          "[cpu][pathtracer]") {
  // A large lamp close to the floor: the BSDF samples find it often enough that both
  // strategies carry weight (a wrong weight on either shows).
  const double le = 2.0, h = 0.3, half = 0.6;
  test::QuadSceneBuilder b;
  b.horizontal(0.0f, 0.0f, 0.0f, 3.0f, test::material(glm::vec3(0.3f)));
  b.horizontal(float(h), 0.0f, 0.0f, float(half),
               test::material(glm::vec3(0.0f), glm::vec3(float(le))));
  const std::vector<glm::dvec3> corners = {
      {-half, h, -half}, {half, h, -half}, {half, h, half}, {-half, h, half}};
  const Camera cam = test::camera({0.0f, 0.2f, 1.6f}, {0.0f, 0.0f, 0.0f}, 60.0f);
  const int size = 16;
  const reference::CameraRays rays(cam, size, size);
  std::vector<double> expected(std::size_t(size * size), -1.0);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const reference::CameraRay ray = rays.at(x, y);
      if (ray.direction.y >= 0.0) continue;
      const glm::dvec3 q = ray.origin + (-ray.origin.y / ray.direction.y) * ray.direction;
      if (std::max(std::abs(q.x), std::abs(q.z)) > 2.9) continue;
      expected[std::size_t(y * size + x)] = polygonIrradianceOverPi(corners, q, {0, 1, 0}, le);
    }
  }
  for (ReferenceStrategy st :
       {ReferenceStrategy::Mis, ReferenceStrategy::BsdfOnly, ReferenceStrategy::LightOnly}) {
    ReferenceSettings s = smallRun(size, 256, 1);
    s.emitterSampling = st;
    const ReferenceImages r = renderReference(b.scene, cam, s);
    const test::ImageCheck c = test::checkImage(r.indirectDiffuse, r.indirectDiffuseError,
                                                [&](std::size_t p) { return expected[p]; });
    INFO(strategyName(st) << ": mean deviation " << c.meanDeviation << " +- " << c.meanSe << " of "
                          << c.meanExpected << ", worst pixel " << c.worstSigmas << " sigma over "
                          << c.pixels << " pixels");
    CHECK(c.pixels > 100);
    CHECK(std::abs(c.meanDeviation) < 4.0 * c.meanSe + 1e-5 * c.meanExpected);
    // BSDF sampling alone leaves some pixels without a single hit of the lamp (standard
    // error 0): per pixel, only MIS is held to its own standard error.
    if (st == ReferenceStrategy::Mis) CHECK(c.worstSigmas < 6.0);
    // A double-counting error (both strategies at full weight) would be a whole mean off.
    CHECK(c.meanSe < 0.05 * c.meanExpected);
  }
}

TEST_CASE("reference: a point light inside a closed sphere", "[cpu][pathtracer]") {
  const double rho = 0.6;
  Scene scene = test::sceneFromTriangles(test::icosphere(4), test::material(glm::vec3(float(rho))));
  Light light;
  light.position = glm::vec3(0.0f);
  light.intensity = 1.0f;  // E = 1 on the unit sphere
  scene.lights = {light};
  const Camera cam = test::camera({0.0f, 0.1f, 0.5f}, {0.2f, 0.0f, -1.0f}, 60.0f);
  // The 5120 facets lie within 0.13% of the unit sphere: E and so the reflected radiance
  // vary by that much.
  const double tessellation = 0.003;
  for (int bounces : {1, 2}) {
    for (ReferenceStrategy st :
         {ReferenceStrategy::Mis, ReferenceStrategy::BsdfOnly, ReferenceStrategy::LightOnly}) {
      if (bounces == 2 && st != ReferenceStrategy::Mis) continue;
      ReferenceSettings s = smallRun(16, 128, bounces);
      s.lightPathSampling = st;
      const ReferenceImages r = renderReference(scene, cam, s);
      const double want = rho / kPi * (bounces == 1 ? 1.0 : 1.0 + rho);
      const test::ImageCheck c = test::checkImage(r.indirectDiffuse, r.indirectDiffuseError,
                                                  [&](std::size_t) { return want; });
      INFO(bounces << " bounces, " << strategyName(st) << ": mean " << c.meanDeviation + want
                   << " +- " << c.meanSe << ", expected " << want);
      CHECK(c.pixels == 256);
      CHECK(std::abs(c.meanDeviation) < 4.0 * c.meanSe + tessellation * want);
      const test::ImageCheck d = meanOf(r.direct, r.aoError);
      CHECK(d.meanDeviation == Approx(rho / kPi).epsilon(tessellation));
    }
  }
}

namespace {

// Renders `scene` with each strategy for `which` and checks that the parts' means agree.
void strategiesAgree(const Scene& scene, const Camera& cam, int bounces, bool emitters) {
  test::ImageCheck diffuse[3], glossy[3];
  const ReferenceStrategy all[3] = {ReferenceStrategy::Mis, ReferenceStrategy::BsdfOnly,
                                    ReferenceStrategy::LightOnly};
  for (int i = 0; i < 3; ++i) {
    ReferenceSettings s = smallRun(16, 192, bounces);
    (emitters ? s.emitterSampling : s.lightPathSampling) = all[i];
    const ReferenceImages r = renderReference(scene, cam, s);
    diffuse[i] = meanOf(r.indirectDiffuse, r.indirectDiffuseError);
    glossy[i] = meanOf(r.glossy, r.glossyError);
  }
  for (int i = 1; i < 3; ++i) {
    for (const auto* part : {diffuse, glossy}) {
      const double a = part[0].meanDeviation, b = part[i].meanDeviation;
      const double se =
          std::sqrt(part[0].meanSe * part[0].meanSe + part[i].meanSe * part[i].meanSe);
      INFO((part == diffuse ? "indirect-diffuse" : "glossy")
           << ": MIS " << a << " +- " << part[0].meanSe << ", " << strategyName(all[i]) << " " << b
           << " +- " << part[i].meanSe);
      CHECK(std::abs(a - b) < 4.0 * se + 1e-9);
    }
  }
  CHECK(diffuse[0].meanDeviation > 0.0);
}

}  // namespace

TEST_CASE("reference: the strategies agree for spot and directional lights and glossy walls",
          "[cpu][pathtracer]") {
  SECTION("a spot light inside a sphere") {
    Scene scene = test::sceneFromTriangles(test::icosphere(3), test::material(glm::vec3(0.5f)));
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {0.0f, 0.5f, 0.0f};
    spot.direction = {0.3f, -1.0f, 0.0f};
    spot.intensity = 2.0f;
    scene.lights = {spot};
    strategiesAgree(scene, test::camera({0.0f, 0.0f, 0.6f}, {0.0f, 0.2f, -1.0f}, 70.0f), 1, false);
  }
  SECTION("a directional light over a glossy floor beside a wall, two bounces") {
    test::QuadSceneBuilder b;
    b.horizontal(0.0f, 0.0f, 0.0f, 2.0f,
                 test::material(glm::vec3(0.6f), glm::vec3(0.0f), 0.3f, 0.4f));
    b.quad({-1, 0, -2}, {-1, 0, 2}, {-1, 2, 2}, {-1, 2, -2},
           test::material(glm::vec3(0.7f, 0.5f, 0.3f)));
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::vec3(-0.5f, -1.0f, 0.3f));
    sun.intensity = 3.0f;
    b.scene.lights = {sun};
    strategiesAgree(b.scene, test::camera({1.0f, 0.6f, 1.5f}, {-1.0f, 0.4f, 0.0f}, 60.0f), 2,
                    false);
  }
  SECTION("a small lamp in a room of glossy walls, two bounces, emitter strategies") {
    test::QuadSceneBuilder b;
    test::room(b, glm::vec3(0.0f), glm::vec3(1.0f),
               test::material(glm::vec3(0.5f), glm::vec3(0.0f), 0.2f, 0.3f));
    b.horizontal(0.9f, 0.5f, 0.5f, 0.1f, test::material(glm::vec3(0.0f), glm::vec3(10.0f)));
    strategiesAgree(b.scene, test::camera({0.5f, 0.4f, 0.1f}, {0.5f, 0.3f, 1.0f}, 70.0f), 2, true);
  }
}

TEST_CASE("reference: paths from a block's edge stay finite", "[cpu][pathtracer]") {
  // A point exactly on a box's top edge, on a side face, seen from the side face's inner half
  // space (from above the box): rays leave it inwards from a point offset into the top face's
  // plane, inside the top face, which Embree hits at distance 0. That distance has no area
  // density: it once made a NaN in 1 of 21 million Cornell box samples.
  const float top = 0.5f;
  Scene scene = test::sceneFromTriangles(test::box({0.0f, 0.0f, 0.0f}, {1.0f, top, 1.0f}),
                                         test::material(glm::vec3(0.7f)));
  Light light;
  light.position = {0.5f, 1.5f, 0.5f};
  scene.lights = {light};
  reference::TracerSettings ts;
  ts.bounces = 2;
  const reference::RayScene rays(flatten(scene));
  const reference::Surfaces surfaces(scene);
  const reference::Lights lights(scene.lights, scene.materials, rays.soup(), rays.bounds());
  const reference::PathTracer tracer(rays, surfaces, lights, ts);
  // The side face x = 1: a triangle with two corners on the top edge.
  std::optional<reference::SurfaceHit> edge;
  const TriangleSoup& soup = rays.soup();
  for (std::uint32_t t = 0; t < soup.size() && !edge; ++t) {
    const glm::dvec3 p[3] = {glm::dvec3(soup.positions[3 * t]),
                             glm::dvec3(soup.positions[3 * t + 1]),
                             glm::dvec3(soup.positions[3 * t + 2])};
    if (p[0].x != 1.0 || p[1].x != 1.0 || p[2].x != 1.0) continue;
    for (int a = 0; a < 3 && !edge; ++a) {
      const glm::dvec3 u = p[a], v = p[(a + 1) % 3];
      if (u.y != double(top) || v.y != double(top)) continue;
      reference::SurfaceHit h;
      h.triangle = t;
      h.position = 0.5 * (u + v);  // exactly on the edge: y = top
      h.faceNormal = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
      h.normal = h.faceNormal;
      h.material = 0;
      edge = h;
    }
  }
  REQUIRE(edge.has_value());
  reference::PrimaryHit x;
  x.hit = true;
  x.wo = glm::normalize(glm::dvec3(-1.0, 1.0, 0.0));  // from above, on the inner side
  x.surface = surfaces.shade(*edge, x.wo);
  REQUIRE(x.surface.normal.x == Approx(-1.0));
  int nonFinite = 0;
  double sum = 0.0;
  for (int i = 0; i < 2000; ++i) {
    reference::Rng rng(5, 0, std::uint64_t(i));
    const reference::PartSample v = tracer.sample(x, rng);
    if (!std::isfinite(v.diffuse.x + v.total.x + v.ao)) ++nonFinite;
    sum += v.diffuse.x;
  }
  CHECK(nonFinite == 0);
  CHECK(std::isfinite(sum));
}
