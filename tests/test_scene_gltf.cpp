// glTF 2.0 loading: the shared Sibenik cathedral (.glb), hand-made .gltf files with
// embedded buffers (tests/data/scene/make_gltf.py), and bad input.
#include <catch2/catch.hpp>

#include "SceneTestUtil.h"

#include <filesystem>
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

}  // namespace

TEST_CASE("gltf: the Sibenik cathedral", "[cpu][scene]") {
  const svo::Scene scene = svo::loadGltf(kShared / "sibenik" / "sibenik.glb");
  CHECK(scene.meshes.size() == 18);
  // 3,832 zero-area triangles: 3,828 with two vertices at the same position, 2 with a
  // repeated index, 2 with exactly collinear vertices.
  CHECK(scene.stats.degenerateTrianglesSkipped == 3832);
  CHECK(scene.triangleCount() == 76647);
  CHECK(scene.triangleCount() == 80479 - scene.stats.degenerateTrianglesSkipped);
  CHECK(scene.stats.trianglesLoaded == scene.triangleCount());
  CHECK(scene.materials.size() == 19);
  CHECK(scene.textures.size() == 3);
  std::size_t textured = 0;
  for (const svo::Material& m : scene.materials) {
    if (m.texture >= 0) {
      ++textured;
      const svo::Texture& t = scene.textures[static_cast<std::size_t>(m.texture)];
      CHECK(t.width > 0);
      CHECK(t.rgba.size() == 4u * static_cast<std::size_t>(t.width * t.height));
    }
  }
  CHECK(textured >= 5);
  const svo::Bounds b = scene.worldBounds();
  CHECK(b.min.x == Approx(-58.0f).margin(2.0));
  CHECK(b.max.y == Approx(30.6f).margin(1.0));
  for (const svo::Mesh& mesh : scene.meshes) {
    CHECK(mesh.normals.size() == mesh.positions.size());
    CHECK(mesh.uvs.size() == mesh.positions.size());
  }
}

TEST_CASE("gltf: node transforms, strides, materials and skipped primitives", "[cpu][scene]") {
  const svo::Scene scene = svo::loadGltf(kData / "quad.gltf");
  REQUIRE(scene.meshes.size() == 2);  // the POINTS primitive is skipped
  CHECK(scene.meshes[0].triangleCount() == 2);
  CHECK(scene.meshes[1].triangleCount() == 1);
  REQUIRE(scene.stats.warnings.size() == 1);
  CHECK_THAT(scene.stats.warnings[0], Contains("quad.gltf"));
  CHECK_THAT(scene.stats.warnings[0], Contains("not TRIANGLES"));

  REQUIRE(scene.materials.size() == 2);  // "glowing", then the default for primitive 1
  const svo::Material& m = scene.materials[0];
  CHECK(m.name == "glowing");
  CHECK(m.albedo == glm::vec3(0.5f, 0.25f, 1.0f));
  CHECK(near(m.emission, glm::vec3(4.0f, 2.0f, 1.0f)));  // times emissiveStrength 4
  CHECK(m.roughness == Approx(0.5f));
  CHECK(m.specular == Approx(1.0f));  // metallic
  REQUIRE(m.texture == 0);
  REQUIRE(scene.textures.size() == 1);
  CHECK(scene.textures[0].width == 1);
  CHECK(scene.textures[0].rgba.size() == 4);
  CHECK(scene.materials[1].albedo == glm::vec3(0.8f));
  CHECK(scene.meshes[1].materials[0] == 1);

  // root: translate (10, 0, 0) * scale 2; child: rotate 90 degrees about +y.
  // (x, y, z) -> (10 + 2z, 2y, -2x); normals (0, 0, 1) -> (1, 0, 0).
  const svo::TriangleSoup soup = svo::flatten(scene);
  REQUIRE(soup.size() == 3);
  CHECK(near(soup.positions[0], glm::vec3(10.0f, 0.0f, 0.0f)));
  CHECK(near(soup.positions[1], glm::vec3(10.0f, 0.0f, -2.0f)));
  CHECK(near(soup.positions[2], glm::vec3(10.0f, 2.0f, -2.0f)));
  CHECK(near(soup.normals[1], glm::vec3(1.0f, 0.0f, 0.0f)));
  CHECK(soup.uvs[1] == glm::vec2(1.0f, 0.0f));  // interleaved, byteStride 32
  CHECK(soup.uvs[2] == glm::vec2(1.0f, 1.0f));
  // The non-indexed triangle at z = 1: (0, 0, 1) -> (12, 0, 0); no normals: face normal.
  CHECK(near(soup.positions[6], glm::vec3(12.0f, 0.0f, 0.0f)));
  CHECK(near(soup.normals[6], glm::vec3(1.0f, 0.0f, 0.0f)));
  CHECK(soup.uvs[6] == glm::vec2(0.0f));
}

TEST_CASE("gltf: a missing file", "[cpu][scene]") {
  const auto path = kData / "no_such_file.glb";
  CHECK_THAT(errorOf([&] { svo::loadGltf(path); }), Equals(path.string() + ": no such file"));
}

TEST_CASE("gltf: malformed JSON", "[cpu][scene]") {
  const std::string message = errorOf([] { svo::loadGltf(kData / "malformed.gltf"); });
  CHECK_THAT(message, Contains("malformed.gltf: "));
  CHECK_THAT(message, Contains("line"));
  CHECK_THAT(message, Contains("expected a valid glTF 2.0 file"));
}

TEST_CASE("gltf: a NaN vertex", "[cpu][scene]") {
  const std::string message = errorOf([] { svo::loadGltf(kData / "nan_vertex.gltf"); });
  CHECK_THAT(message, Contains("nan_vertex.gltf: mesh 0 \"tri\" primitive 0: vertex 2"));
  CHECK_THAT(message, Contains("non-finite"));
}

TEST_CASE("gltf: an index out of range", "[cpu][scene]") {
  const std::string message = errorOf([] { svo::loadGltf(kData / "bad_index.gltf"); });
  CHECK_THAT(message, Contains("bad_index.gltf: mesh 0 \"tri\" primitive 0"));
  CHECK_THAT(message, Contains("vertex index 7"));
  CHECK_THAT(message, Contains("expected an index below the vertex count 3"));
}

TEST_CASE("gltf: a missing texture image is a warning", "[cpu][scene]") {
  const svo::Scene scene = svo::loadGltf(kData / "missing_texture.gltf");
  REQUIRE(scene.materials.size() == 1);
  CHECK(scene.materials[0].texture == -1);
  CHECK(scene.textures.empty());
  bool named = false;
  for (const std::string& w : scene.stats.warnings) {
    CHECK_THAT(w, Contains("missing_texture.gltf"));
    named = named || (w.find("material \"plain\"") != std::string::npos &&
                      w.find("no_such_texture.png") != std::string::npos);
  }
  CHECK(named);
}

TEST_CASE("gltf: an accessor past the end of its buffer", "[cpu][scene]") {
  const std::string message = errorOf([] { svo::loadGltf(kData / "short_buffer.gltf"); });
  CHECK_THAT(message, Contains("short_buffer.gltf: mesh 0 \"tri\" primitive 0, accessor 0"));
  CHECK_THAT(message, Contains("runs past the end"));
}

TEST_CASE("gltf: a node that is its own ancestor", "[cpu][scene]") {
  const std::string message = errorOf([] { svo::loadGltf(kData / "node_cycle.gltf"); });
  CHECK_THAT(message, Contains("node_cycle.gltf: node 0: is its own ancestor"));
}
