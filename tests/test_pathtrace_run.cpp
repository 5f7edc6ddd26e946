// How the reference runs and is kept: the same images for any thread count and any split
// into rounds (counter-based seeds), stopping at the target noise, progress reports, the
// cache key and the cache (written whole, read back equal, reused), and bad settings.
#include <catch2/catch.hpp>

#include <filesystem>
#include <stdexcept>

#include "ReferenceTestUtil.h"
#include "TempDir.h"
#include "reference/ReferenceCache.h"
#include "scene/SceneLoader.h"

using namespace svo;

namespace {

// A small lit scene with every part non-zero: a glossy floor, a wall, a lamp, a point light.
Scene smallScene() {
  test::QuadSceneBuilder b;
  b.horizontal(0.0f, 0.0f, 0.0f, 1.0f,
               test::material(glm::vec3(0.6f), glm::vec3(0.0f), 0.3f, 0.5f));
  b.quad({-1, 0, -1}, {-1, 0, 1}, {-1, 1, 1}, {-1, 1, -1},
         test::material(glm::vec3(0.7f, 0.2f, 0.2f)));
  // A lamp on the wall, facing the camera.
  b.quad({-0.99f, 0.3f, -0.2f}, {-0.99f, 0.3f, 0.2f}, {-0.99f, 0.5f, 0.2f}, {-0.99f, 0.5f, -0.2f},
         test::material(glm::vec3(0.5f), glm::vec3(4.0f)));
  Light l;
  l.position = {0.2f, 0.7f, 0.3f};
  l.intensity = 0.5f;
  b.scene.lights = {l};
  return b.scene;
}

Camera smallCamera() {
  return test::camera({0.8f, 0.6f, 1.8f}, {-0.3f, 0.2f, 0.0f}, 60.0f);
}

bool sameImages(const ReferenceImages& a, const ReferenceImages& b) {
  for (const std::string& name : referencePartNames()) {
    if (a.image(name)->rgba != b.image(name)->rgba) return false;
  }
  return a.totalError.rgba == b.totalError.rgba && a.meshId.rgba == b.meshId.rgba;
}

}  // namespace

TEST_CASE("reference: the images do not depend on threads or rounds", "[cpu][pathtracer]") {
  const Scene scene = smallScene();
  ReferenceSettings s;
  s.width = 20;
  s.height = 16;
  s.maxSpp = 24;
  s.targetRse = 0.0;
  s.firstRoundSpp = 24;
  s.threads = 1;
  const ReferenceImages one = renderReference(scene, smallCamera(), s);
  s.threads = 3;
  const ReferenceImages three = renderReference(scene, smallCamera(), s);
  s.firstRoundSpp = 5;  // rounds 5, then the rest
  const ReferenceImages rounds = renderReference(scene, smallCamera(), s);
  CHECK(one.spp == 24);
  CHECK(sameImages(one, three));
  CHECK(sameImages(one, rounds));
  s.seed = 2;
  const ReferenceImages otherSeed = renderReference(scene, smallCamera(), s);
  CHECK_FALSE(sameImages(one, otherSeed));
  for (const char* part : {"direct", "indirect-diffuse", "glossy", "ao", "total", "emission"}) {
    INFO(part);
    REQUIRE(one.part(part) != nullptr);
    CHECK(one.part(part)->mean.x > 0.0);
    CHECK(one.part(part)->litPixels > 0);
  }
}

TEST_CASE("reference: it stops at the target noise and reports progress", "[cpu][pathtracer]") {
  const Scene scene = smallScene();
  ReferenceSettings s;
  s.width = 16;
  s.height = 16;
  s.targetRse = 0.05;
  s.maxSpp = 1 << 16;
  int reports = 0, rounds = 0, lastSpp = 0;
  bool grew = true;
  const ReferenceImages r =
      renderReference(scene, smallCamera(), s, [&](const ReferenceProgress& p) {
        ++reports;
        if (!p.roundFinished) return;
        ++rounds;
        grew = grew && p.sppDone > lastSpp;
        lastSpp = p.sppDone;
      });
  INFO("stopped at " << r.spp << " spp after " << rounds << " rounds");
  CHECK(rounds >= 2);
  CHECK(grew);
  CHECK(lastSpp == r.spp);
  CHECK(r.spp < s.maxSpp);
  for (const ReferencePart& p : r.parts) {
    INFO(p.name << " rse " << p.rse);
    if (p.noisy) CHECK(p.rse <= 0.05);
    if (!p.noisy) CHECK(p.rse == 0.0);
  }
  // The image-mean noise is far below the per-pixel one.
  CHECK(r.part("indirect-diffuse")->imageMeanRse < 0.2 * r.part("indirect-diffuse")->rse);
  // Half the samples would not have met the target: the per-pixel noise falls as 1/sqrt(n).
  s.maxSpp = r.spp / 4;
  const ReferenceImages quarter = renderReference(scene, smallCamera(), s);
  double worst = 0.0;
  for (const ReferencePart& p : quarter.parts) worst = std::max(worst, p.rse);
  CHECK(worst > 0.05);
}

TEST_CASE("reference: the cache key, files and reuse", "[cpu][pathtracer]") {
  const Scene scene = smallScene();
  const Camera cam = smallCamera();
  ReferenceSettings s;
  s.width = 16;
  s.height = 12;
  s.maxSpp = 8;
  s.targetRse = 0.0;
  const std::string key = referenceKey(scene, cam, s);
  CHECK(key.rfind("_test_quads_-16x12-", 0) == 0);  // "<test quads>" made file-name safe
  {
    ReferenceSettings t = s;
    t.threads = 7;  // never changes the images
    CHECK(referenceKey(scene, cam, t) == key);
    t.maxSpp = 9;
    CHECK(referenceKey(scene, cam, t) != key);
    t = s;
    t.bounces = 2;
    CHECK(referenceKey(scene, cam, t) != key);
    Camera c = cam;
    c.fovYDegrees += 1.0f;
    CHECK(referenceKey(scene, c, s) != key);
    Scene other = scene;
    other.materials[0].albedo.x = 0.61f;
    CHECK(referenceKey(other, cam, s) != key);
    other = scene;
    other.lights[0].intensity = 0.6f;
    CHECK(referenceKey(other, cam, s) != key);
  }
  const test::TempDir dir("svo-reference-cache");
  const CachedReference first = cachedReference(scene, cam, s, dir.path);
  CHECK_FALSE(first.fromCache);
  CHECK(first.folder == dir.path / key);
  CHECK(std::filesystem::is_regular_file(first.folder / "reference.json"));
  for (const char* f : {"direct.pfm", "indirect-diffuse.pfm", "glossy.pfm", "ao.pfm", "total.pfm",
                        "emission.pfm", "total-stderr.pfm", "mesh-id.pfm"}) {
    INFO(f);
    CHECK(std::filesystem::is_regular_file(first.folder / f));
  }
  // Nothing half-written is left beside the entry.
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path)) {
    ++entries;
    CHECK(e.path().filename() == key);
  }
  CHECK(entries == 1);

  const CachedReference second = cachedReference(scene, cam, s, dir.path);
  CHECK(second.fromCache);
  CHECK(second.images.spp == first.images.spp);
  CHECK(second.images.key == key);
  CHECK(second.images.meshNames == first.images.meshNames);
  for (const std::string& name : referencePartNames()) {
    INFO(name);
    CHECK(second.images.image(name)->rgba == first.images.image(name)->rgba);
    CHECK(second.images.part(name)->mean.y == Approx(first.images.part(name)->mean.y));
    CHECK(second.images.part(name)->rse == Approx(first.images.part(name)->rse));
  }
  // A different key is not read from this entry.
  CHECK_FALSE(readReference(first.folder, "another-key").has_value());
  // A broken entry (a file missing) is rendered again and replaced.
  std::filesystem::remove(first.folder / "glossy.pfm");
  const CachedReference third = cachedReference(scene, cam, s, dir.path);
  CHECK_FALSE(third.fromCache);
  CHECK(std::filesystem::is_regular_file(first.folder / "glossy.pfm"));
}

TEST_CASE("reference: the default Cornell box's key names it", "[cpu][pathtracer]") {
  const Scene scene = loadDefaultScene();
  ReferenceSettings s;
  const std::string key = referenceKey(scene, *scene.camera, s);
  CHECK(key.rfind("default-256x256-", 0) == 0);
  // The AO cube does not depend on the depth, so neither does the key.
  ReferenceSettings d = s;
  d.gridDepth = 8;
  CHECK(referenceKey(scene, *scene.camera, d) == key);
}

TEST_CASE("reference: bad settings are rejected by name", "[cpu][pathtracer]") {
  const Scene scene = smallScene();
  auto message = [&](ReferenceSettings s) -> std::string {
    try {
      renderReference(scene, smallCamera(), s);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no error";
  };
  ReferenceSettings s;
  s.bounces = 0;
  CHECK_THAT(message(s), Catch::Contains("bounces 0, expected 1 to 64"));
  s = ReferenceSettings{};
  s.width = 0;
  CHECK_THAT(message(s), Catch::Contains("image size 0x256"));
  s = ReferenceSettings{};
  s.maxSpp = 0;
  CHECK_THAT(message(s), Catch::Contains("samples per pixel 0"));
  s = ReferenceSettings{};
  s.targetRse = -1.0;
  CHECK_THAT(message(s), Catch::Contains("target relative standard error"));
}
