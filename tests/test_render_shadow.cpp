// Shadow maps with PCF: a square occluder between a light and the floor. Floor points deep
// inside the geometric shadow get no light, points clearly outside get the unshadowed
// reference, and partial values appear only near the shadow's edge (the PCF penumbra).
// Run for each light type, so that the cube map (point), the perspective map (spot) and the
// orthographic map (directional) are all checked; and for a point light casting sideways
// onto a wall, so that another cube face than -Y is used.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

#include "GlTestContext.h"
#include "RenderTestUtil.h"
#include "render/ReferenceShading.h"
#include "render/ShadowMaps.h"

using namespace svo;

namespace {

Material grey() {
  Material m;
  m.albedo = glm::vec3(0.6f);
  return m;
}

Camera camera(const glm::vec3& position, const glm::vec3& target) {
  Camera c;
  c.position = position;
  c.target = target;
  c.fovYDegrees = 50.0f;
  c.nearPlane = 0.01f;
  c.farPlane = 20.0f;
  return c;
}

struct ShadowCounts {
  int deep = 0, lit = 0, partial = 0, partialFarFromEdge = 0;
  double worstDeep = 0.0;  // largest visibility deep inside the shadow
  double worstLit = 1.0;   // smallest visibility clearly outside
};

// `receiver` picks the receiving surface's pixels; `edgeDistance` is the signed distance of
// a receiver point from the geometric shadow's edge (negative inside the shadow).
ShadowCounts classify(const test::RenderedFrame& f, const Scene& scene,
                      const std::function<bool(const glm::vec3&)>& receiver,
                      const std::function<float(const glm::vec3&)>& edgeDistance, float band) {
  ShadowCounts c;
  for (int y = 0; y < f.direct.height; ++y) {
    for (int x = 0; x < f.direct.width; ++x) {
      const glm::vec4 pw = f.position.at(x, y);
      const glm::vec3 p(pw);
      if (pw.w == 0.0f || !receiver(p)) continue;
      SurfacePoint s;
      s.position = p;
      s.normal = glm::normalize(glm::vec3(f.normal.at(x, y)));
      s.albedo = glm::vec3(f.albedo.at(x, y));
      const double reference = referenceDirect(scene.lights[0], s, f.cameraPosition).x;
      if (reference < 1e-4) continue;
      const double v = double(f.direct.at(x, y).x) / reference;
      const float e = edgeDistance(p);
      if (e < -band) {
        ++c.deep;
        c.worstDeep = std::max(c.worstDeep, v);
      } else if (e > band) {
        ++c.lit;
        c.worstLit = std::min(c.worstLit, v);
      }
      if (v > 0.1 && v < 0.9) {
        ++c.partial;
        if (std::abs(e) > band) ++c.partialFarFromEdge;
      }
    }
  }
  return c;
}

// Signed distance from a square of half-size h centred on the origin (2D, negative inside).
float squareDistance(float u, float v, float h) {
  return std::max(std::abs(u), std::abs(v)) - h;
}

}  // namespace

TEST_CASE("render: an occluder darkens the floor; PCF gives partial values only at the edge",
          "[gl][render]") {
  const float occluderY = 0.5f, half = 0.2f;
  struct Case {
    const char* name;
    LightType type;
    float shadowHalf;  // the geometric shadow's half-size on the floor
  };
  const Case cases[] = {{"point", LightType::Point, 0.4f},
                        {"spot", LightType::Spot, 0.4f},
                        {"directional", LightType::Directional, 0.2f}};
  for (const Case& k : cases) {
    SECTION(k.name) {
      Light light;
      light.type = k.type;
      light.position = {0.0f, 1.0f, 0.0f};
      light.direction = {0.0f, -1.0f, 0.0f};
      light.innerAngleDegrees = 50.0f;
      light.outerAngleDegrees = 60.0f;
      light.intensity = 1.0f;
      test::QuadSceneBuilder b;
      b.horizontal(0.0f, 0.0f, 0.0f, 1.5f, grey());
      b.horizontal(occluderY, 0.0f, 0.0f, half, grey());
      b.scene.lights.push_back(light);
      RenderSettings s = test::testSettings(96, 96);
      s.shadows.resolution = 256;
      s.shadows.pcfRadius = 2;
      // Low and to the side, so that the camera sees the floor under the occluder.
      const test::RenderedFrame f =
          test::renderFrame(b.scene, camera({0.0f, 0.35f, 1.6f}, {0.0f, 0.0f, 0.0f}), s);
      // The band around the edge where PCF may blur: 2.5 (r + 1) shadow-map texels at the
      // floor (the kernel is 2r + 1 taps, each bilinear, plus the normal offset).
      const LightView view =
          makeLightViewGeometry(light, b.scene.worldBounds(), s.shadows.resolution);
      const float texel = k.type == LightType::Directional ? view.texelSize : view.texelSize * 1.2f;
      const float band = 2.5f * float(s.shadows.pcfRadius + 1) * texel;
      const ShadowCounts c = classify(
          f, b.scene, [](const glm::vec3& p) { return std::abs(p.y) < 1e-4f; },
          [&](const glm::vec3& p) { return squareDistance(p.x, p.z, k.shadowHalf); }, band);
      INFO(k.name << ": band " << band << ", deep " << c.deep << " (worst " << c.worstDeep
                  << "), lit " << c.lit << " (worst " << c.worstLit << "), partial " << c.partial
                  << " (" << c.partialFarFromEdge << " away from the edge)");
      CHECK(c.deep > 20);
      CHECK(c.lit > 500);
      CHECK(c.worstDeep < 0.01);         // in shadow: no light
      CHECK(c.worstLit > 0.99);          // lit: the unshadowed value, no acne
      CHECK(c.partial > 5);              // the penumbra exists...
      CHECK(c.partialFarFromEdge == 0);  // ...and only at the edge
    }
  }
}

TEST_CASE("render: a point light's cube map shadows a wall beside it", "[gl][render]") {
  // Light at the origin, a wall at x = 1 facing it, an occluder at x = 0.5: the shadow on the
  // wall is the occluder's square scaled by 2, seen through the +X face of the cube map.
  Light light;
  light.type = LightType::Point;
  light.position = {0.0f, 0.0f, 0.0f};
  light.intensity = 1.0f;
  test::QuadSceneBuilder b;
  b.quad({1.0f, -1.0f, -1.0f}, {1.0f, 1.0f, -1.0f}, {1.0f, 1.0f, 1.0f}, {1.0f, -1.0f, 1.0f},
         grey());
  // Off-centre occluder, so that a flipped face would put the shadow in the wrong place.
  const float cy = 0.15f, cz = -0.1f, h = 0.1f;
  b.quad({0.5f, cy - h, cz - h}, {0.5f, cy + h, cz - h}, {0.5f, cy + h, cz + h},
         {0.5f, cy - h, cz + h}, grey());
  b.scene.lights.push_back(light);
  RenderSettings s = test::testSettings(96, 96);
  s.shadows.resolution = 256;
  s.shadows.pcfRadius = 2;
  const test::RenderedFrame f =
      test::renderFrame(b.scene, camera({-0.2f, 0.3f, 0.4f}, {1.0f, 0.1f, -0.1f}), s);
  const ShadowCounts c = classify(
      f, b.scene, [](const glm::vec3& p) { return std::abs(p.x - 1.0f) < 1e-4f; },
      [&](const glm::vec3& p) {
        return squareDistance(p.y - 2.0f * cy, p.z - 2.0f * cz, 2.0f * h);
      },
      0.06f);
  INFO("deep " << c.deep << " (worst " << c.worstDeep << "), lit " << c.lit << " (worst "
               << c.worstLit << "), partial " << c.partial << " (" << c.partialFarFromEdge
               << " away from the edge)");
  CHECK(c.deep > 50);
  CHECK(c.lit > 500);
  CHECK(c.worstDeep < 0.01);
  CHECK(c.worstLit > 0.99);
  CHECK(c.partial > 5);
  CHECK(c.partialFarFromEdge == 0);
}
