// flatten(): world-space triangles, normals through the inverse transpose, fallbacks.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/TriangleSoup.h"

namespace {

bool near(const glm::vec3& a, const glm::vec3& b) {
  return glm::length(a - b) < 1e-5f;
}

svo::Scene twoMeshScene() {
  svo::Scene scene;
  scene.materials.resize(2);
  svo::Mesh tilted;  // the plane x = y, under a non-uniform scale
  tilted.name = "tilted";
  tilted.positions = {{0, 0, 0}, {1, 1, 0}, {0, 0, 1}};
  const glm::vec3 n = glm::normalize(glm::vec3(-1, 1, 0));  // against the winding
  const float nan = std::numeric_limits<float>::quiet_NaN();
  tilted.normals = {n, glm::vec3(0.0f), glm::vec3(nan, 0.0f, 0.0f)};
  tilted.indices = {0, 1, 2};
  tilted.materials = {1};
  tilted.transform = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 1.0f, 1.0f));
  svo::Mesh moving;
  moving.name = "moving";
  moving.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  moving.indices = {0, 1, 2};
  moving.materials = {0};
  moving.uvs = {{0, 0}, {1, 0}, {0, 1}};
  moving.transform = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 5));
  moving.dynamic = true;
  scene.meshes = {tilted, moving};
  return scene;
}

}  // namespace

TEST_CASE("soup: positions, normals through the inverse transpose, fallbacks", "[cpu][scene]") {
  const svo::Scene scene = twoMeshScene();
  CHECK(scene.triangleCount() == 2);
  const svo::TriangleSoup soup = svo::flatten(scene);
  REQUIRE(soup.size() == 2);
  REQUIRE(soup.positions.size() == 6);
  REQUIRE(soup.normals.size() == 6);
  REQUIRE(soup.uvs.size() == 6);
  CHECK(near(soup.positions[1], glm::vec3(2, 1, 0)));
  // The plane x = y scaled by 2 in x becomes x = 2y: normal (1, -2, 0) / sqrt(5) by the
  // winding; the file normal points the other way.
  const glm::vec3 expected = glm::normalize(glm::vec3(1, -2, 0));
  CHECK(near(soup.normals[0], -expected));
  // A zero and a NaN normal fall back to the face normal.
  CHECK(near(soup.normals[1], expected));
  CHECK(near(soup.normals[2], expected));
  CHECK(soup.uvs[0] == glm::vec2(0.0f));  // no uvs
  CHECK(soup.materials[0] == 1);
  CHECK(near(soup.positions[4], glm::vec3(1, 0, 5)));
  CHECK(near(soup.normals[4], glm::vec3(0, 0, 1)));
  CHECK(soup.uvs[4] == glm::vec2(1, 0));
}

TEST_CASE("soup: static and dynamic filters, world bounds", "[cpu][scene]") {
  const svo::Scene scene = twoMeshScene();
  const svo::TriangleSoup staticSoup = svo::flatten(scene, svo::MeshFilter::Static);
  const svo::TriangleSoup dynamicSoup = svo::flatten(scene, svo::MeshFilter::Dynamic);
  REQUIRE(staticSoup.size() == 1);
  REQUIRE(dynamicSoup.size() == 1);
  CHECK(staticSoup.materials[0] == 1);
  CHECK(dynamicSoup.materials[0] == 0);
  const svo::Bounds b = scene.worldBounds();
  CHECK(near(b.min, glm::vec3(0, 0, 0)));
  CHECK(near(b.max, glm::vec3(2, 1, 5)));
  CHECK(svo::Scene{}.worldBounds().empty());
  CHECK(svo::flatten(svo::Scene{}).size() == 0);
}
