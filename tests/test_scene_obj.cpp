// OBJ/MTL loading: the shared Cornell box and bunny, hand-made files, and bad input.
#include <catch2/catch.hpp>

#include "TempDir.h"

#include "SceneTestUtil.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "scene/SceneError.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"

using Catch::Matchers::Contains;
using Catch::Matchers::Equals;

namespace {

using svo::test::errorOf;
using svo::test::near;

const std::filesystem::path& kData = svo::test::kSceneData;
const std::filesystem::path& kShared = svo::test::kSharedScenes;

const svo::Material* findMaterial(const svo::Scene& scene, const std::string& name) {
  for (const svo::Material& m : scene.materials) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

}  // namespace

TEST_CASE("obj: the shared Cornell box", "[cpu][scene]") {
  const auto path = kShared / "cornell-box" / "CornellBox-Original.obj";
  const svo::Scene scene = svo::loadObj(path);
  CHECK(scene.source == path.string());
  // Groups floor, ceiling, backWall, rightWall, leftWall, shortBox and light: the file puts
  // "g shortBox" after the short box's faces (they join leftWall) and "g tallBox" after the
  // tall box's (they form shortBox), so tallBox has no faces. 6 quads for walls and light,
  // 6 for each box.
  CHECK(scene.meshes.size() == 7);
  CHECK(scene.triangleCount() == 36);
  CHECK(scene.stats.trianglesLoaded == 36);
  CHECK(scene.stats.degenerateTrianglesSkipped == 0);
  const svo::Material* light = findMaterial(scene, "light");
  const svo::Material* left = findMaterial(scene, "leftWall");
  REQUIRE((light && left));
  CHECK(light->emission.x == Approx(17.0f));
  CHECK(light->emission.y == Approx(12.0f));
  CHECK(light->emission.z == Approx(4.0f));
  CHECK(left->albedo.x == Approx(0.63f));
  CHECK(left->albedo.y == Approx(0.065f));
  CHECK(left->roughness == Approx(std::sqrt(2.0f / 12.0f)));  // Ns 10
  const svo::Bounds b = scene.worldBounds();
  CHECK(b.min.y == Approx(0.0f).margin(1e-6));
  CHECK(b.max.y == Approx(1.99f).margin(0.01));
}

TEST_CASE("obj: the Stanford bunny", "[cpu][scene]") {
  const svo::Scene scene = svo::loadObj(kShared / "bunny" / "stanford-bunny.obj");
  // 69,451 faces in the file, none of them zero-area.
  CHECK(scene.stats.degenerateTrianglesSkipped == 0);
  CHECK(scene.triangleCount() == 69451 - scene.stats.degenerateTrianglesSkipped);
  CHECK(scene.stats.trianglesLoaded == scene.triangleCount());
  REQUIRE(scene.materials.size() == 1);  // no .mtl: the default material
  CHECK(scene.materials[0].albedo == glm::vec3(0.8f));
  const svo::Bounds b = scene.worldBounds();
  CHECK(b.size().y == Approx(0.15f).margin(0.01));
}

TEST_CASE("obj: shapes, MTL materials, textures, normals and uvs", "[cpu][scene]") {
  const svo::Scene scene = svo::loadObj(kData / "two_shapes.obj");
  CHECK(scene.stats.warnings.empty());
  REQUIRE(scene.meshes.size() == 2);
  CHECK(scene.meshes[0].name == "triangle");
  CHECK(scene.meshes[1].name == "quad");
  CHECK(scene.meshes[0].triangleCount() == 1);
  CHECK(scene.meshes[1].triangleCount() == 2);  // the four-vertex face, triangulated
  REQUIRE(scene.materials.size() == 2);

  const svo::Material& painted = scene.materials[0];
  CHECK(painted.name == "painted");
  CHECK(painted.albedo == glm::vec3(0.5f, 0.25f, 1.0f));
  CHECK(painted.emission == glm::vec3(1.0f, 2.0f, 3.0f));
  CHECK(painted.specular == Approx(0.2f));
  CHECK(painted.roughness == Approx(std::sqrt(2.0f / 100.0f)));  // Ns 98
  REQUIRE(painted.texture == 0);
  REQUIRE(scene.textures.size() == 1);
  const svo::Texture& checker = scene.textures[0];
  CHECK(checker.width == 2);
  CHECK(checker.height == 2);
  REQUIRE(checker.rgba.size() == 16);
  CHECK(checker.rgba[0] == 255);  // top left red
  CHECK(checker.rgba[1] == 0);
  CHECK(checker.rgba[5] == 255);   // top right green
  CHECK(checker.rgba[10] == 255);  // bottom left blue

  const svo::Material& fallback = scene.materials[1];
  CHECK(fallback.albedo == glm::vec3(0.8f));
  CHECK(fallback.texture == -1);
  CHECK(scene.meshes[0].materials[0] == 1);
  CHECK(scene.meshes[1].materials == std::vector<std::uint32_t>{0, 0});

  CHECK(scene.meshes[0].normals.size() == 3);
  CHECK(scene.meshes[0].uvs.empty());
  CHECK(scene.meshes[1].normals.empty());
  CHECK(scene.meshes[1].uvs.size() == 4);

  const svo::TriangleSoup soup = svo::flatten(scene);
  REQUIRE(soup.size() == 3);
  CHECK(soup.normals[0] == glm::vec3(0.0f, 0.0f, 1.0f));  // the file's (0, 0, 2), normalised
  CHECK(soup.uvs[0] == glm::vec2(0.0f));                  // no uvs
  CHECK(soup.normals[3] == glm::vec3(0.0f, 0.0f, 1.0f));  // face normal of the quad
  CHECK(soup.uvs[4] == glm::vec2(1.0f, 1.0f));  // vt 1 0, v flipped to the top-row convention
}

TEST_CASE("obj: a missing texture is a warning and the material keeps its albedo", "[cpu][scene]") {
  const svo::Scene scene = svo::loadObj(kData / "missing_texture.obj");
  REQUIRE(scene.materials.size() == 1);
  CHECK(scene.materials[0].texture == -1);
  CHECK(scene.materials[0].albedo.x == Approx(0.6f));
  CHECK(scene.textures.empty());
  REQUIRE(scene.stats.warnings.size() == 1);
  CHECK_THAT(scene.stats.warnings[0], Contains("no_such_texture.png"));
  CHECK_THAT(scene.stats.warnings[0], Contains("missing_texture.mtl"));
  CHECK_THAT(scene.stats.warnings[0], Contains("\"wood\""));
}

TEST_CASE("obj: zero-area triangles are skipped and counted", "[cpu][scene]") {
  const svo::Scene scene = svo::loadObj(kData / "degenerate.obj");
  CHECK(scene.triangleCount() == 2);
  CHECK(scene.stats.trianglesLoaded == 2);
  CHECK(scene.stats.degenerateTrianglesSkipped == 3);
  REQUIRE(scene.stats.warnings.size() == 1);
  CHECK_THAT(scene.stats.warnings[0], Contains("degenerate.obj"));
  CHECK_THAT(scene.stats.warnings[0], Contains("skipped 3 zero-area triangles"));
  CHECK(scene.meshes[0].materials.size() == 2);
}

TEST_CASE("obj: a missing file", "[cpu][scene]") {
  const auto path = kData / "no_such_file.obj";
  CHECK_THAT(errorOf([&] { svo::loadObj(path); }), Equals(path.string() + ": no such file"));
  CHECK_THAT(errorOf([&] { svo::loadScene(path); }), Equals(path.string() + ": no such file"));
}

TEST_CASE("obj: the text nan in a vertex", "[cpu][scene]") {
  // tinyobjloader alone would read "nan" as 0; the loader reports it.
  const std::string message = errorOf([] { svo::loadObj(kData / "nan_vertex.obj"); });
  CHECK_THAT(message, Contains("nan_vertex.obj: line 3: vertex 3"));
  CHECK_THAT(message, Contains("\"nan\""));
  CHECK_THAT(message, Contains("expected finite"));
}

TEST_CASE("obj: an infinite vertex coordinate", "[cpu][scene]") {
  const std::string message = errorOf([] { svo::loadObj(kData / "inf_vertex.obj"); });
  CHECK_THAT(message, Contains("inf_vertex.obj: line 2: vertex 2"));
  CHECK_THAT(message, Contains("1e999"));
}

TEST_CASE("obj: a vertex coordinate that is not a number", "[cpu][scene]") {
  const std::string message = errorOf([] { svo::loadObj(kData / "bad_number.obj"); });
  CHECK_THAT(message, Contains("bad_number.obj: line 3: vertex 3"));
  CHECK_THAT(message, Contains("\"one\" is not a number"));
}

TEST_CASE("obj: a face index out of range", "[cpu][scene]") {
  const std::string message = errorOf([] { svo::loadObj(kData / "bad_index.obj"); });
  CHECK_THAT(message, Contains("bad_index.obj: line 4"));
  CHECK_THAT(message, Contains("out of range"));
}

TEST_CASE("obj: a malformed face line", "[cpu][scene]") {
  const std::string message = errorOf([] { svo::loadObj(kData / "malformed.obj"); });
  CHECK_THAT(message, Contains("malformed.obj: line 4"));
  CHECK_THAT(message, Contains("expected a valid OBJ file"));
}

TEST_CASE("obj: a file without faces has no triangles", "[cpu][scene]") {
  const auto path = kData / "empty.obj";
  CHECK_THAT(errorOf([&] { svo::loadObj(path); }),
             Equals(path.string() + ": the scene has no triangles"));
}

TEST_CASE("obj: a missing material library is a warning", "[cpu][scene]") {
  const svo::test::TempDir dir("svo-test-scene-obj");
  const auto path = dir.path / "no_mtl.obj";
  {
    std::ofstream out(path);
    out << "mtllib no_such_library.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl stone\nf 1 2 3\n";
  }
  const svo::Scene scene = svo::loadObj(path);
  CHECK(scene.triangleCount() == 1);
  REQUIRE(scene.materials.size() == 1);
  CHECK(scene.materials[0].name == "default");
  REQUIRE_FALSE(scene.stats.warnings.empty());
  CHECK_THAT(scene.stats.warnings[0], Contains("no_mtl.obj"));
  CHECK_THAT(scene.stats.warnings[0], Contains("no_such_library.mtl"));
}
