// The direct-lighting pass against known answers: the radiance of a Lambertian plane under a
// point light (rho / pi * I / h^2), the spot cone, a directional light, and the CPU reference
// (src/render/ReferenceShading.cpp) at every pixel, on the G-buffer's own surface points.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "GlTestContext.h"
#include "RenderTestUtil.h"
#include "render/ReferenceShading.h"

using namespace svo;

namespace {

Material lambert(const glm::vec3& albedo) {
  Material m;
  m.albedo = albedo;
  return m;
}

Camera lookingAt(const glm::vec3& position, const glm::vec3& target, float fov = 60.0f) {
  Camera c;
  c.position = position;
  c.target = target;
  c.fovYDegrees = fov;
  c.nearPlane = 0.01f;
  c.farPlane = 20.0f;
  return c;
}

SurfacePoint surfaceAt(const test::RenderedFrame& f, int x, int y) {
  SurfacePoint s;
  s.position = glm::vec3(f.position.at(x, y));
  const glm::vec4 n = f.normal.at(x, y);
  s.normal = glm::normalize(glm::vec3(n));
  s.roughness = n.w;
  const glm::vec4 a = f.albedo.at(x, y);
  s.albedo = glm::vec3(a);
  s.specular = a.w;
  return s;
}

struct ReferenceComparison {
  int covered = 0;
  int lit = 0;  // pixels whose reference is above 1% of the largest
  double maxRelative = 0.0;
};

// Compares the direct target with the unshadowed CPU reference of each covered pixel. The
// relative error is taken against max(reference, 1% of the image's largest reference).
ReferenceComparison compareWithReference(const test::RenderedFrame& f, const Scene& scene) {
  std::vector<glm::dvec3> ref(std::size_t(f.direct.width * f.direct.height), glm::dvec3(0.0));
  double largest = 0.0;
  for (int y = 0; y < f.direct.height; ++y) {
    for (int x = 0; x < f.direct.width; ++x) {
      if (f.position.at(x, y).w == 0.0f) continue;
      glm::dvec3 sum(0.0);
      for (const Light& l : scene.lights)
        sum += referenceDirect(l, surfaceAt(f, x, y), f.cameraPosition);
      ref[std::size_t(y * f.direct.width + x)] = sum;
      largest = std::max({largest, sum.x, sum.y, sum.z});
    }
  }
  ReferenceComparison c;
  for (int y = 0; y < f.direct.height; ++y) {
    for (int x = 0; x < f.direct.width; ++x) {
      if (f.position.at(x, y).w == 0.0f) continue;
      ++c.covered;
      const glm::dvec3 r = ref[std::size_t(y * f.direct.width + x)];
      if (std::max({r.x, r.y, r.z}) > 0.01 * largest) ++c.lit;
      const glm::dvec3 got(glm::vec3(f.direct.at(x, y)));
      for (int k = 0; k < 3; ++k) {
        const double rel = std::abs(got[k] - r[k]) / std::max(r[k], 0.01 * largest);
        c.maxRelative = std::max(c.maxRelative, rel);
      }
    }
  }
  return c;
}

}  // namespace

TEST_CASE(
    "render: a Lambertian plane under a point light reflects rho/pi * I / h^2 at the foot point",
    "[gl][render]") {
  const glm::vec3 rho(0.5f, 0.25f, 0.75f);
  const float h = 0.8f;
  Light light;
  light.type = LightType::Point;
  light.position = {0.0f, h, 0.0f};
  light.intensity = 2.0f;  // W/sr
  light.color = {1.0f, 0.5f, 0.25f};
  test::QuadSceneBuilder b;
  b.horizontal(0.0f, 0.0f, 0.0f, 3.0f, lambert(rho));
  b.scene.lights.push_back(light);
  // An odd image size: the centre pixel's ray is the camera's axis, through the foot point.
  const test::RenderedFrame f = test::renderFrame(
      b.scene, lookingAt({0.0f, 2.0f, 1.2f}, {0.0f, 0.0f, 0.0f}), test::testSettings(65, 65));
  const glm::vec3 foot = glm::vec3(f.position.at(32, 32));
  CHECK(glm::length(foot) < 1e-4f);
  const glm::vec3 got = glm::vec3(f.direct.at(32, 32));
  for (int k = 0; k < 3; ++k) {
    const double expected = double(rho[k]) / std::numbers::pi * double(light.intensity) *
                            double(light.color[k]) / double(h * h);
    INFO("channel " << k << ": expected " << expected << ", rendered " << got[k]);
    // Tolerance 0.2%: the albedo is stored as a half float (relative error <= 2^-11), the
    // rest is single-precision arithmetic; shadow-map self-shadowing would show as far more.
    CHECK(std::abs(double(got[k]) - expected) <= 2e-3 * expected);
    // The compositing pass passes it through unchanged (no emission, AO 1, weights 1).
    CHECK(f.linear.at(32, 32)[k] == Approx(got[k]).epsilon(1e-6));
  }
  // Every other pixel against the CPU reference: same tolerance, relative to the value or
  // to 1% of the brightest pixel where the value is smaller.
  const ReferenceComparison c = compareWithReference(f, b.scene);
  CHECK(c.covered == 65 * 65);
  CHECK(c.maxRelative < 2e-3);
}

TEST_CASE("render: a spot light gives zero outside its outer cone and the reference inside",
          "[gl][render]") {
  Light spot;
  spot.type = LightType::Spot;
  spot.position = {0.2f, 1.0f, -0.1f};
  spot.direction = glm::normalize(glm::vec3(0.2f, -1.0f, 0.1f));
  spot.innerAngleDegrees = 15.0f;
  spot.outerAngleDegrees = 25.0f;
  spot.intensity = 3.0f;
  test::QuadSceneBuilder b;
  b.horizontal(0.0f, 0.0f, 0.0f, 3.0f, lambert(glm::vec3(0.7f)));
  b.scene.lights.push_back(spot);
  const test::RenderedFrame f = test::renderFrame(
      b.scene, lookingAt({0.0f, 2.5f, 0.6f}, {0.2f, 0.0f, 0.0f}), test::testSettings(96, 96));
  int outside = 0, inside = 0, between = 0;
  for (int y = 0; y < 96; ++y) {
    for (int x = 0; x < 96; ++x) {
      const glm::vec3 p = glm::vec3(f.position.at(x, y));
      const float angle =
          glm::degrees(std::acos(glm::dot(glm::normalize(p - spot.position), spot.direction)));
      const glm::vec3 d = glm::vec3(f.direct.at(x, y));
      if (angle > spot.outerAngleDegrees + 0.05f) {
        ++outside;
        INFO("pixel " << x << "," << y << " at " << angle << " degrees");
        CHECK(d == glm::vec3(0.0f));  // exactly zero: smoothstep is 0 below its lower edge
      } else if (angle < spot.innerAngleDegrees) {
        ++inside;
      } else {
        ++between;
      }
    }
  }
  // The frame must hold all three regions, or the checks above say nothing.
  CHECK(outside > 1000);
  CHECK(inside > 200);
  CHECK(between > 200);
  const ReferenceComparison c = compareWithReference(f, b.scene);
  CHECK(c.lit > 400);
  CHECK(c.maxRelative < 2e-3);
}

TEST_CASE("render: a directional light and a glossy material match the CPU reference",
          "[gl][render]") {
  Light sun;
  sun.type = LightType::Directional;
  sun.direction = glm::normalize(glm::vec3(0.4f, -1.0f, -0.3f));
  sun.intensity = 1.5f;  // W/m^2
  sun.color = {1.0f, 0.9f, 0.8f};
  Material glossy = lambert({0.3f, 0.5f, 0.2f});
  glossy.specular = 0.04f;
  glossy.roughness = 0.4f;
  test::QuadSceneBuilder b;
  b.horizontal(0.0f, 0.0f, 0.0f, 2.0f, glossy);
  // A tilted quad facing the light, in front of the camera.
  b.quad({-0.5f, 0.1f, 0.5f}, {0.5f, 0.1f, 0.5f}, {0.5f, 0.8f, 0.2f}, {-0.5f, 0.8f, 0.2f},
         lambert({0.8f, 0.2f, 0.2f}));
  b.scene.lights.push_back(sun);
  RenderSettings s = test::testSettings(64, 64);
  s.shadows.enabled = false;  // the quad shadows the floor; the reference has no shadows
  const test::RenderedFrame f =
      test::renderFrame(b.scene, lookingAt({0.3f, 1.5f, 2.0f}, {0.0f, 0.2f, 0.0f}), s);
  const ReferenceComparison c = compareWithReference(f, b.scene);
  CHECK(c.covered > 2500);
  CHECK(c.lit > 2500);
  // Tolerance 0.5%: half-float normals (relative error 2^-11 per component) move the GGX
  // lobe's peak more than they move a Lambertian value.
  CHECK(c.maxRelative < 5e-3);
}
