// The demo without GL: the controls reach the renderer's and the cone tracer's settings, the
// camera controller moves with given input, camera paths parse (and fail clearly), the
// dynamic object's path, the scene preparation and the smoothed timings.
#include <catch2/catch.hpp>

#include <cmath>

#include "demo/CameraController.h"
#include "demo/CameraPath.h"
#include "demo/DemoScene.h"
#include "demo/DemoState.h"
#include "scene/SceneLoader.h"

using namespace svo;
using namespace svo::demo;

namespace {

Bounds box(float size) {
  Bounds b;
  b.extend(glm::vec3(0.0f));
  b.extend(glm::vec3(size));
  return b;
}

Camera cameraAt(const glm::vec3& position, const glm::vec3& target) {
  Camera c;
  c.position = position;
  c.target = target;
  return c;
}

}  // namespace

TEST_CASE("demo controls: every panel parameter reaches the renderer and cone settings",
          "[cpu][demo]") {
  DemoControls c;
  const IndirectSettings i0 = indirectSettings(c);
  const RenderSettings r0 = renderSettings(c, 320, 200);
  CHECK(r0.width == 320);
  CHECK(r0.height == 200);
  CHECK(i0.cones.skipEmpty);
  CHECK(i0.diffuse);
  CHECK(i0.glossy);

  SECTION("empty-space skipping") {
    c.frame.skipEmpty = false;
    CHECK_FALSE(indirectSettings(c).cones.skipEmpty);
    CHECK(compare(DemoControls{}, c).settings);
  }
  SECTION("aperture, step, cone set, AO falloff, indirect scale") {
    c.frame.apertureDegrees = 30.0f;
    c.frame.stepFactor = 1.25f;
    c.frame.coneSet = ConeSet::Icosahedron;
    c.frame.aoFalloff = 5.0f;
    c.frame.indirectScale = 2;
    const IndirectSettings i = indirectSettings(c);
    CHECK(i.cones.apertureDegrees == 30.0f);
    CHECK(i.cones.stepFactor == 1.25f);
    CHECK(i.cones.set == ConeSet::Icosahedron);
    CHECK(i.cones.aoFalloff == 5.0f);
    CHECK(i.scale == 2);
    CHECK(compare(DemoControls{}, c).settings);
    CHECK_FALSE(compare(DemoControls{}, c).rebuildOctree);
  }
  SECTION("exposure and tone map") {
    c.frame.exposureEv = 1.5f;
    c.frame.toneMap = ToneMap::Reinhard;
    const RenderSettings r = renderSettings(c, 1, 1);
    CHECK(r.composite.exposureEv == 1.5f);
    CHECK(r.composite.toneMap == ToneMap::Reinhard);
    CHECK(compare(DemoControls{}, c).settings);
  }
  SECTION("effect switches zero their blend factors; the weights pass through") {
    c.frame.weightDirect = 0.5f;
    c.frame.weightIndirect = 2.0f;
    c.frame.weightGlossy = 0.25f;
    c.frame.weightAo = 0.75f;
    RenderSettings r = renderSettings(c, 1, 1);
    CHECK(r.composite.direct == 0.5f);
    CHECK(r.composite.indirectDiffuse == 2.0f);
    CHECK(r.composite.glossy == 0.25f);
    CHECK(r.composite.ao == 0.75f);
    c.frame.direct = c.frame.indirect = c.frame.glossy = c.frame.ao = false;
    r = renderSettings(c, 1, 1);
    CHECK(r.composite.direct == 0.0f);
    CHECK(r.composite.indirectDiffuse == 0.0f);
    CHECK(r.composite.glossy == 0.0f);
    CHECK(r.composite.ao == 0.0f);
    const IndirectSettings i = indirectSettings(c);
    CHECK_FALSE(i.diffuse);  // neither indirect light nor AO: no diffuse cones
    CHECK_FALSE(i.glossy);
  }
  SECTION("AO alone still traces the diffuse cones") {
    c.frame.indirect = false;
    CHECK(indirectSettings(c).diffuse);
    CHECK(renderSettings(c, 1, 1).composite.indirectDiffuse == 0.0f);
  }
  SECTION("soft shadows, shadow maps, ambient") {
    c.frame.softShadows = true;
    c.frame.shadowApertureDegrees = 12.0f;
    c.frame.shadows = false;
    c.frame.shadowResolution = 128;
    c.frame.pcfRadius = 3;
    c.frame.ambient = false;
    const IndirectSettings i = indirectSettings(c);
    CHECK(i.softShadows);
    CHECK(i.shadowApertureDegrees == 12.0f);
    const RenderSettings r = renderSettings(c, 1, 1);
    CHECK_FALSE(r.shadows.enabled);
    CHECK(r.shadows.resolution == 128);
    CHECK(r.shadows.pcfRadius == 3);
    CHECK_FALSE(r.ambient);
  }
  SECTION("depth rebuilds the octree; the light and the view are not settings") {
    c.depth = 7;
    CHECK(compare(DemoControls{}, c).rebuildOctree);
    DemoControls v;
    v.view = View::Voxels;
    v.light.position.x = 3.0f;
    const ControlChanges ch = compare(DemoControls{}, v);
    CHECK_FALSE(ch.settings);
    CHECK_FALSE(ch.rebuildOctree);
    CHECK(ch.light);
  }
  SECTION("frame size: the render scale, and a minimized window renders nothing") {
    c.renderScale = 2;
    CHECK(frameSize(c, 640, 360) == glm::ivec2(320, 180));
    CHECK(frameSize(c, 1, 1) == glm::ivec2(1, 1));
    CHECK(frameSize(c, 0, 0) == glm::ivec2(0, 0));
  }
  SECTION("the light controls round-trip, the direction normalized, colour clamped") {
    Light l;
    LightControls lc = lightControlsOf(l);
    lc.position = {1.0f, 2.0f, 3.0f};
    lc.direction = {0.0f, 0.0f, -2.0f};
    lc.color = {2.0f, 0.5f, -1.0f};
    lc.intensity = 7.0f;
    applyLight(lc, l);
    CHECK(l.position == glm::vec3(1.0f, 2.0f, 3.0f));
    CHECK(l.direction == glm::vec3(0.0f, 0.0f, -1.0f));
    CHECK(l.color == glm::vec3(1.0f, 0.5f, 0.0f));
    CHECK(l.intensity == 7.0f);
  }
}

TEST_CASE("demo camera controller: fly, look, orbit and speed from the scene's size",
          "[cpu][demo]") {
  const Camera start = cameraAt({0.5f, 0.5f, 3.0f}, {0.5f, 0.5f, 0.5f});
  CameraController cam(start, box(1.0f));
  const float diagonal = std::sqrt(3.0f);
  CHECK(cam.speed() == Approx(0.25f * diagonal));
  CHECK(cam.forward().z == Approx(-1.0f).margin(1e-6));
  CHECK(cam.position() == start.position);

  SECTION("W for one second moves by the speed along the view direction") {
    CameraInput in;
    in.forward = true;
    in.dt = 1.0f;
    cam.update(in);
    CHECK(cam.position().z == Approx(3.0f - 0.25f * diagonal));
    CHECK(cam.position().x == Approx(0.5f));
    in.forward = false;
    in.right = true;  // looking along -z, right is +x
    const glm::vec3 before = cam.position();
    cam.update(in);
    const glm::vec3 moved = cam.position() - before;
    CHECK(glm::length(moved) == Approx(0.25f * diagonal));
    CHECK(glm::dot(moved, glm::cross(cam.forward(), glm::vec3(0, 1, 0))) > 0.0f);
    in.right = false;
    in.fast = true;
    in.up = true;
    const glm::vec3 b2 = cam.position();
    cam.update(in);
    CHECK(cam.position().y - b2.y == Approx(4.0f * 0.25f * diagonal));
  }
  SECTION("speed scales with the scene") {
    CameraController big(cameraAt({5.0f, 5.0f, 30.0f}, {5.0f, 5.0f, 5.0f}), box(10.0f));
    CHECK(big.speed() == Approx(10.0f * cam.speed()));
  }
  SECTION("the mouse turns the fly camera only while looking") {
    CameraInput in;
    in.mouseDelta = {100.0f, 0.0f};
    cam.update(in);
    CHECK(cam.forward().z == Approx(-1.0f).margin(1e-6));
    in.look = true;
    const float yaw = cam.yaw();
    cam.update(in);
    CHECK(cam.yaw() - yaw == Approx(100.0f * CameraController::kLookRadiansPerPixel));
    CHECK(cam.position() == start.position);  // turning does not move
    in.mouseDelta = {0.0f, -100000.0f};       // far up: pitch stops below 90 degrees
    cam.update(in);
    CHECK(cam.pitch() == Approx(glm::radians(89.0f)).margin(1e-4));
  }
  SECTION("orbit: dragging turns about the pivot at a fixed distance; the wheel dollies") {
    cam.setMode(CameraMode::Orbit);
    CHECK(cam.position().z == Approx(3.0f));  // switching keeps the view
    const glm::vec3 pivot = cam.pivot();
    const float d0 = glm::length(cam.position() - pivot);
    CameraInput in;
    in.drag = true;
    in.mouseDelta = {250.0f, 40.0f};
    cam.update(in);
    CHECK(glm::length(cam.position() - pivot) == Approx(d0));
    CHECK(cam.position().x != Approx(0.5f));
    const Camera c = cam.camera();
    CHECK(glm::dot(glm::normalize(c.target - c.position), glm::normalize(pivot - c.position)) ==
          Approx(1.0f));
    in = CameraInput{};
    in.scroll = 2.0f;
    cam.update(in);
    CHECK(glm::length(cam.position() - pivot) == Approx(d0 * 0.85f * 0.85f));
    cam.setMode(CameraMode::Fly);
    CHECK(glm::length(cam.position() - pivot) == Approx(d0 * 0.85f * 0.85f));
  }
}

TEST_CASE("demo camera path: key frames interpolate, bad files name the line", "[cpu][demo]") {
  const CameraPath p = CameraPath::parse(
      "# t px py pz tx ty tz\n0 0 0 4 0 0 0\n\n2 2 0 4 0 0 0  # second\n", "p.txt");
  REQUIRE(p.keys().size() == 2);
  CHECK(p.duration() == 2.0f);
  CHECK(p.at(1.0f).position.x == Approx(1.0f));
  CHECK(p.at(-1.0f).position.x == 0.0f);
  CHECK(p.at(5.0f).position.x == 2.0f);
  CHECK_THROWS_WITH(CameraPath::parse("0 0 0 4 0 0 0\n1 2 3\n", "p.txt"),
                    Catch::Contains("p.txt:2: 3 values, expected 7"));
  CHECK_THROWS_WITH(CameraPath::parse("0 0 0 4 0 0 0\n1 x 0 4 0 0 0\n", "p.txt"),
                    Catch::Contains("p.txt:2: 'x' is not a number"));
  CHECK_THROWS_WITH(CameraPath::parse("1 0 0 4 0 0 0\n1 0 0 5 0 0 0\n", "p.txt"),
                    Catch::Contains("times must increase"));
  CHECK_THROWS_WITH(CameraPath::parse("1 0 0 4 0 0 0\n", "p.txt"),
                    Catch::Contains("1 key frame(s), expected at least 2"));
  CHECK_THROWS_WITH(CameraPath::parse("0 1 1 1 1 1 1\n1 0 0 4 0 0 0\n", "p.txt"),
                    Catch::Contains("target equals the position"));
  CHECK_THROWS_WITH(CameraPath::load("/nonexistent/svo-path.txt"),
                    Catch::Contains("/nonexistent/svo-path.txt: cannot open"));
  const CameraPath orbit = CameraPath::orbit({0.0f, 1.0f, 2.0f}, {0.0f, 0.0f, 0.0f}, 4.0f, 0.5f);
  CHECK(orbit.at(0.0f).position.z == Approx(2.0f));
  CHECK(orbit.at(4.0f).position.z == Approx(-2.0f).margin(1e-5));
  CHECK(orbit.at(2.0f).position.y == Approx(1.0f));
  CHECK(glm::length(glm::vec2(orbit.at(1.3f).position.x, orbit.at(1.3f).position.z)) ==
        Approx(2.0f).epsilon(0.01));
}

TEST_CASE("demo animation: the dynamic object starts at rest and stays within its amplitude",
          "[cpu][demo]") {
  const glm::vec3 towards(1.0f, 0.0f, 1.0f);
  CHECK(glm::length(animationOffset(0.0f, 1.0f, 0.1f, towards)) == Approx(0.0f).margin(1e-7));
  CHECK(glm::length(animationOffset(4.0f, 1.0f, 0.1f, towards)) == Approx(0.0f).margin(1e-6));
  float farthest = 0.0f;
  for (int i = 1; i < 40; ++i) {
    const glm::vec3 o = animationOffset(float(i) * 0.1f, 1.0f, 0.1f, towards);
    farthest = std::max(farthest, glm::length(o));
    CHECK(o.y >= -1e-7f);
  }
  CHECK(farthest > 0.05f);
  CHECK(farthest <= 0.1f * 1.2f);
  // At half a period the object is farthest towards the centre.
  const glm::vec3 half = animationOffset(2.0f, 1.0f, 0.1f, towards);
  CHECK(glm::dot(half, glm::normalize(towards)) == Approx(0.1f));
  // Twice the speed: the same place in half the time.
  CHECK(animationOffset(1.0f, 2.0f, 0.1f, towards) == animationOffset(2.0f, 1.0f, 0.1f, towards));
}

TEST_CASE("demo scene: the default scene's short_block moves, other scenes get a cube and a light",
          "[cpu][demo]") {
  DemoScene d = prepareDemoScene(loadDefaultScene());
  REQUIRE(d.dynamicMeshes.size() == 1);
  CHECK(d.scene.meshes[d.dynamicMeshes[0]].name == "short_block");
  CHECK(d.scene.meshes[d.dynamicMeshes[0]].dynamic);
  CHECK(d.scene.lights.size() == 1);  // its own
  const glm::mat4 rest = d.rest[0];
  d.place({0.1f, 0.0f, 0.0f});
  CHECK(d.scene.meshes[d.dynamicMeshes[0]].transform[3].x == Approx(rest[3].x + 0.1f));
  d.place(glm::vec3(0.0f));
  CHECK(d.scene.meshes[d.dynamicMeshes[0]].transform == rest);

  Scene plain = loadDefaultScene();
  plain.lights.clear();
  for (Mesh& m : plain.meshes) {
    if (m.name == "short_block") m.name = "block";
  }
  const std::size_t meshes = plain.meshes.size();
  const DemoScene e = prepareDemoScene(plain);
  REQUIRE(e.scene.meshes.size() == meshes + 1);
  CHECK(e.scene.meshes.back().name == "demo_cube");
  CHECK(e.scene.meshes.back().triangleCount() == 12);
  CHECK(e.scene.lights.size() == 1);
  CHECK(e.amplitude > 0.0f);
}

TEST_CASE("demo timing history: EMA, history length and first-appearance order", "[cpu][demo]") {
  TimingHistory h(3, 0.5);
  h.add("b", 10.0);
  h.add("a", 2.0);
  h.add("b", 10.0);  // twice in a frame: summed
  h.endFrame();
  CHECK(h.find("b")->smoothed == 20.0);
  CHECK(h.names() == std::vector<std::string>{"b", "a"});
  for (int i = 0; i < 4; ++i) {
    h.add("b", 0.0);
    h.endFrame();
  }
  CHECK(h.find("b")->smoothed == Approx(20.0 / 16.0));
  CHECK(h.find("b")->history.size() == 3);
  CHECK(h.find("a")->history.size() == 1);
  CHECK(h.frames() == 5);
}
