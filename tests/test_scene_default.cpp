// The embedded default scene (scenes/cornell-box.json): contents and orientation.
#include <catch2/catch.hpp>

#include <string>

#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"

using Catch::Matchers::Contains;

namespace {

const svo::Mesh* findMesh(const svo::Scene& scene, const std::string& name) {
  for (const svo::Mesh& mesh : scene.meshes) {
    if (mesh.name == name) return &mesh;
  }
  return nullptr;
}

const svo::Material* findMaterial(const svo::Scene& scene, const std::string& name) {
  for (const svo::Material& material : scene.materials) {
    if (material.name == name) return &material;
  }
  return nullptr;
}

// The world-space triangles of one mesh, from flatten(), as [first, first + count).
struct Range {
  std::size_t first = 0;
  std::size_t count = 0;
};

Range rangeOf(const svo::Scene& scene, const std::string& name) {
  std::size_t first = 0;
  for (const svo::Mesh& mesh : scene.meshes) {
    if (mesh.name == name) return {first, mesh.triangleCount()};
    first += mesh.triangleCount();
  }
  FAIL("no mesh " << name);
  return {};
}

glm::vec3 centroid(const svo::TriangleSoup& soup, std::size_t t) {
  return (soup.positions[3 * t] + soup.positions[3 * t + 1] + soup.positions[3 * t + 2]) / 3.0f;
}

glm::vec3 faceNormal(const svo::TriangleSoup& soup, std::size_t t) {
  const glm::vec3* p = &soup.positions[3 * t];
  return glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
}

}  // namespace

TEST_CASE("default scene: the Cornell box meshes, materials and counts", "[cpu][scene]") {
  const svo::Scene scene = svo::loadDefaultScene();
  CHECK(scene.source == "<default>");
  REQUIRE(scene.meshes.size() == 8);  // 5 walls + light + 2 blocks
  for (const char* name : {"floor", "ceiling", "back_wall", "left_wall", "right_wall", "light",
                           "short_block", "tall_block"}) {
    INFO(name);
    CHECK(findMesh(scene, name) != nullptr);
  }
  CHECK(scene.triangleCount() == 32);  // 6 quads + 2 blocks x 5 quads, 2 triangles each
  CHECK(scene.stats.trianglesLoaded == 32);
  CHECK(scene.stats.degenerateTrianglesSkipped == 0);
  CHECK(scene.stats.warnings.empty());
  CHECK(scene.textures.empty());
  for (const svo::Mesh& mesh : scene.meshes) CHECK_FALSE(mesh.dynamic);

  REQUIRE(scene.materials.size() == 4);
  const svo::Material* red = findMaterial(scene, "red");
  const svo::Material* green = findMaterial(scene, "green");
  const svo::Material* white = findMaterial(scene, "white");
  const svo::Material* light = findMaterial(scene, "light");
  REQUIRE((red && green && white && light));
  CHECK(red->albedo.x == Approx(0.63f));
  CHECK(green->albedo.y == Approx(0.45f));
  CHECK(white->albedo.z == Approx(0.73f));
  CHECK(light->emission.x == Approx(17.0f));
  CHECK(light->emission.y == Approx(12.0f));
  CHECK(light->emission.z == Approx(4.0f));
  CHECK(red->emission == glm::vec3(0.0f));
  const svo::Mesh* leftWall = findMesh(scene, "left_wall");
  CHECK(scene.materials[leftWall->materials[0]].name == "red");
  CHECK(scene.materials[findMesh(scene, "right_wall")->materials[0]].name == "green");
  CHECK(scene.materials[findMesh(scene, "light")->materials[0]].name == "light");

  // Millimetres scaled to metres.
  const svo::Bounds bounds = scene.worldBounds();
  CHECK(bounds.min.x == Approx(0.0f).margin(1e-6));
  CHECK(bounds.min.y == Approx(0.0f).margin(1e-6));
  CHECK(bounds.min.z == Approx(0.0f).margin(1e-6));
  CHECK(bounds.max.x == Approx(0.556f));
  CHECK(bounds.max.y == Approx(0.5488f));
  CHECK(bounds.max.z == Approx(0.5592f));
}

TEST_CASE("default scene: camera, light and voxel settings", "[cpu][scene]") {
  const svo::Scene scene = svo::loadDefaultScene();
  REQUIRE(scene.camera.has_value());
  CHECK(scene.camera->position.x == Approx(0.278f));
  CHECK(scene.camera->position.y == Approx(0.273f));
  CHECK(scene.camera->position.z == Approx(-0.8f));
  CHECK(scene.camera->target.z == Approx(-0.799f));
  CHECK(scene.camera->up == glm::vec3(0.0f, 1.0f, 0.0f));
  CHECK(scene.camera->fovYDegrees == Approx(39.3f));
  CHECK(scene.camera->nearPlane < scene.camera->farPlane);

  REQUIRE(scene.lights.size() == 1);
  const svo::Light& light = scene.lights[0];
  CHECK(light.type == svo::LightType::Point);
  CHECK(light.position.x == Approx(0.278f));
  CHECK(light.position.z == Approx(0.2795f));
  // Just under the light quad (y = 0.5487), inside the box.
  CHECK(light.position.y < 0.5487f);
  CHECK(light.position.y > 0.5f);
  CHECK(light.intensity > 0.0f);
  CHECK(light.color.x == Approx(1.0f));
  CHECK(light.color.x > light.color.z);  // warm

  CHECK(scene.voxels.depth == 6);
  REQUIRE(scene.voxels.bounds.has_value());
  const svo::Bounds world = scene.worldBounds();
  for (int k = 0; k < 3; ++k) {
    CHECK(scene.voxels.bounds->min[k] < world.min[k]);
    CHECK(scene.voxels.bounds->max[k] > world.max[k]);
    CHECK(scene.voxels.bounds->max[k] - world.max[k] < 0.05f);  // a small margin
  }
}

TEST_CASE("default scene: walls face into the box, blocks face out", "[cpu][scene]") {
  const svo::Scene scene = svo::loadDefaultScene();
  const svo::TriangleSoup soup = svo::flatten(scene);
  REQUIRE(soup.size() == 32);
  const glm::vec3 boxCentre = scene.worldBounds().center();
  for (const char* name : {"floor", "ceiling", "back_wall", "left_wall", "right_wall", "light"}) {
    const Range range = rangeOf(scene, name);
    for (std::size_t t = range.first; t < range.first + range.count; ++t) {
      INFO(name << " triangle " << t - range.first);
      const glm::vec3 n = faceNormal(soup, t);
      CHECK(glm::dot(n, glm::normalize(boxCentre - centroid(soup, t))) > 0.1f);
      // The shading normal (there are no file normals) is the face normal.
      CHECK(glm::dot(soup.normals[3 * t], n) == Approx(1.0f));
    }
  }
  const Range floor = rangeOf(scene, "floor");
  CHECK(faceNormal(soup, floor.first).y == Approx(1.0f));
  const Range light = rangeOf(scene, "light");
  CHECK(faceNormal(soup, light.first).y == Approx(-1.0f));

  for (const char* name : {"short_block", "tall_block"}) {
    const Range range = rangeOf(scene, name);
    glm::vec3 blockCentre(0.0f);
    for (std::size_t t = range.first; t < range.first + range.count; ++t) {
      blockCentre += centroid(soup, t);
    }
    blockCentre /= static_cast<float>(range.count);
    for (std::size_t t = range.first; t < range.first + range.count; ++t) {
      INFO(name << " triangle " << t - range.first);
      CHECK(glm::dot(faceNormal(soup, t), centroid(soup, t) - blockCentre) > 0.0f);
    }
  }
}

TEST_CASE("default scene: the light quad lies under the ceiling, inside it", "[cpu][scene]") {
  const svo::Scene scene = svo::loadDefaultScene();
  const svo::Mesh* light = findMesh(scene, "light");
  REQUIRE(light != nullptr);
  for (const glm::vec3& p : light->positions) {
    const glm::vec3 w(light->transform * glm::vec4(p, 1.0f));
    CHECK(w.y < 0.5488f);
    CHECK(w.y > 0.548f);
    CHECK((w.x >= 0.213f - 1e-6f && w.x <= 0.343f + 1e-6f));
    CHECK((w.z >= 0.227f - 1e-6f && w.z <= 0.332f + 1e-6f));
  }
  CHECK_THAT(scene.source, Contains("default"));
}
