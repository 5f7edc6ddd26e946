// The JSON scene file: meshes from files and inline, transforms, settings, and every kind
// of bad input, each reported with the file and the object path.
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

// A valid scene with one inline triangle; `extra` is spliced in as further top-level keys
// and `meshExtra` into the mesh object.
std::string sceneText(const std::string& extra, const std::string& meshExtra = "") {
  return R"({ "materials": { "white": { "albedo": [0.7, 0.7, 0.7] } },
  "meshes": [ { "name": "tri", "material": "white",
                "triangles": [ [[0, 0, 0], [1, 0, 0], [0, 1, 0]] ])" +
         meshExtra + R"( } ])" + extra + "\n}";
}

std::string parseError(const std::string& text) {
  return errorOf([&] { svo::parseSceneFile(text, kData, "inline.json"); });
}

}  // namespace

TEST_CASE("scene file: meshes from an OBJ with transforms, inline geometry, settings",
          "[cpu][scene]") {
  const auto path = kData / "scene_with_obj.json";
  const svo::Scene scene = svo::loadSceneFile(path);
  CHECK(scene.source == path.string());
  REQUIRE(scene.meshes.size() == 5);
  CHECK(scene.meshes[0].name == "shapes/triangle");
  CHECK(scene.meshes[1].name == "shapes/quad");
  CHECK(scene.meshes[2].name == "shapes_grey/triangle");
  CHECK(scene.meshes[4].name == "floor");
  CHECK(scene.triangleCount() == 7);
  CHECK(scene.stats.trianglesLoaded == 7);

  // grey, textured, then the OBJ's painted and default; checker.png is loaded once.
  REQUIRE(scene.materials.size() == 4);
  CHECK(scene.materials[0].name == "grey");
  CHECK(scene.materials[1].name == "textured");
  CHECK(scene.materials[1].roughness == Approx(0.25f));
  CHECK(scene.materials[2].name == "painted");
  CHECK(scene.textures.size() == 1);
  CHECK(scene.materials[1].texture == 0);
  CHECK(scene.materials[2].texture == 0);
  CHECK(scene.meshes[1].materials[0] == 2);  // the OBJ's own material
  CHECK(scene.meshes[2].materials[0] == 0);  // "material": "grey" overrides
  CHECK(scene.meshes[3].materials[0] == 0);

  // shapes: scale 2, rotate 90 degrees about z, translate (1, 2, 3): (x, y, z) ->
  // (1 - 2y, 2 + 2x, 3 + 2z). The quad's vertex (1, 0, 0) goes to (1, 4, 3).
  const svo::Mesh& quad = scene.meshes[1];
  const glm::vec3 a(quad.transform * glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
  CHECK(near(a, glm::vec3(1.0f, 4.0f, 3.0f)));
  const glm::vec3 b(quad.transform * glm::vec4(1.0f, 1.0f, 0.0f, 1.0f));
  CHECK(near(b, glm::vec3(-1.0f, 4.0f, 3.0f)));
  // shapes_grey: scale (1, 2, 3) then rotate 180 degrees about y: (x, y, z) -> (-x, 2y, -3z).
  const glm::vec3 c(scene.meshes[3].transform * glm::vec4(1.0f, 1.0f, 1.0f, 1.0f));
  CHECK(near(c, glm::vec3(-1.0f, 2.0f, -3.0f)));
  CHECK(scene.meshes[2].dynamic);
  CHECK(scene.meshes[3].dynamic);
  CHECK_FALSE(scene.meshes[0].dynamic);

  const svo::TriangleSoup dynamicSoup = svo::flatten(scene, svo::MeshFilter::Dynamic);
  const svo::TriangleSoup staticSoup = svo::flatten(scene, svo::MeshFilter::Static);
  CHECK(dynamicSoup.size() == 3);
  CHECK(staticSoup.size() == 4);
  // The triangle's file normal (0, 0, 1) under scale (1, 2, 3) and the half turn: (0, 0, -1).
  CHECK(near(dynamicSoup.normals[0], glm::vec3(0.0f, 0.0f, -1.0f)));

  REQUIRE(scene.camera.has_value());
  CHECK(scene.camera->position == glm::vec3(0.0f, 1.0f, 5.0f));
  CHECK(scene.camera->fovYDegrees == Approx(45.0f));  // the default
  REQUIRE(scene.lights.size() == 2);
  CHECK(scene.lights[0].type == svo::LightType::Directional);
  CHECK(scene.lights[0].intensity == Approx(3.0f));
  CHECK(scene.lights[1].type == svo::LightType::Spot);
  CHECK(near(scene.lights[1].direction, glm::vec3(0.0f, -1.0f, 0.0f)));  // normalised
  CHECK(scene.lights[1].outerAngleDegrees == Approx(30.0f));
  CHECK(scene.voxels.depth == 7);
  REQUIRE(scene.voxels.bounds.has_value());
  CHECK(scene.voxels.bounds->min == glm::vec3(-4.0f));
}

TEST_CASE("scene file: an unknown key names the file, the object and the allowed keys",
          "[cpu][scene]") {
  const std::string message = errorOf([] { svo::loadSceneFile(kData / "unknown_key.json"); });
  CHECK_THAT(message, Contains("unknown_key.json: meshes[2].transform: unknown key \"rotat\""));
  CHECK_THAT(message, Contains("expected one of \"translate\", \"rotate\", \"scale\""));
  CHECK_THAT(parseError(sceneText(R"(, "author": "me")")),
             Contains("inline.json: top level: unknown key \"author\""));
  CHECK_THAT(parseError(sceneText(R"(, "voxels": { "depth": 5, "size": 2 })")),
             Contains("inline.json: voxels: unknown key \"size\""));
  // A key that belongs to another light type is unknown too.
  CHECK_THAT(
      parseError(sceneText(
          R"(, "lights": [ { "type": "directional", "direction": [0, -1, 0], "position": [0, 1, 0] } ])")),
      Contains("inline.json: lights[0]: unknown key \"position\""));
}

TEST_CASE("scene file: malformed JSON names the file and the line", "[cpu][scene]") {
  const std::string message = errorOf([] { svo::loadSceneFile(kData / "malformed.json"); });
  CHECK_THAT(message, Contains("malformed.json: line 4, column"));
  CHECK_THAT(message, Contains("syntax error"));
  CHECK_THAT(parseError("{ \"meshes\": [ 1e999 ] }"),
             Contains("inline.json: line 1, column 15: number overflow"));
}

TEST_CASE("scene file: a wrong type", "[cpu][scene]") {
  CHECK_THAT(parseError(R"({ "materials": { "white": { "albedo": "grey" } }, "meshes": [] })"),
             Equals("inline.json: materials.white.albedo: got a string, expected an array of 3 "
                    "numbers [x, y, z]"));
  CHECK_THAT(parseError(sceneText("", R"(, "dynamic": "yes")")),
             Contains("inline.json: meshes[0].dynamic: got a string, expected true or false"));
  CHECK_THAT(parseError("[1, 2]"), Contains("inline.json: top level: got an array"));
  CHECK_THAT(parseError(sceneText(R"(, "camera": { "position": [0, 0, 1], "target": 0 })")),
             Contains("inline.json: camera.target: got a number (0), expected an array of 3"));
}

TEST_CASE("scene file: a wrong array length", "[cpu][scene]") {
  CHECK_THAT(parseError(sceneText("", R"(, "transform": { "translate": [1, 2] })")),
             Contains("inline.json: meshes[0].transform.translate: got an array of 2 elements, "
                      "expected an array of 3 numbers"));
  CHECK_THAT(parseError(R"({ "materials": { "w": {} },
    "meshes": [ { "name": "q", "material": "w", "quads": [ [[0,0,0], [1,0,0], [1,1,0]] ] } ] })"),
             Contains("inline.json: meshes[0].quads[0]: got an array of 3 elements, expected a "
                      "quad: an array of 4 vertices"));
  CHECK_THAT(parseError(R"({ "materials": { "w": {} },
    "meshes": [ { "name": "t", "material": "w", "triangles": [ [[0,0,0], [1,0], [1,1,0]] ] } ] })"),
             Contains("inline.json: meshes[0].triangles[0][1]: got an array of 2 elements"));
}

TEST_CASE("scene file: an unknown material", "[cpu][scene]") {
  const std::string message = parseError(R"({ "materials": { "white": {}, "red": {} },
    "meshes": [ { "name": "t", "material": "blue", "triangles": [ [[0,0,0], [1,0,0], [0,1,0]] ] } ] })");
  CHECK_THAT(message, Contains("inline.json: meshes[0].material: unknown material \"blue\""));
  CHECK_THAT(message, Contains("expected one of \"red\", \"white\""));
}

TEST_CASE("scene file: an unknown light type", "[cpu][scene]") {
  CHECK_THAT(parseError(sceneText(R"(, "lights": [ { "type": "area" } ])")),
             Contains("inline.json: lights[0].type: unknown light type \"area\", expected "
                      "\"point\", \"spot\" or \"directional\""));
  CHECK_THAT(parseError(sceneText(R"(, "lights": [ { "type": "point" } ])")),
             Contains("inline.json: lights[0]: the key \"position\" is missing"));
}

TEST_CASE("scene file: a voxel depth outside 4..10", "[cpu][scene]") {
  CHECK_THAT(parseError(sceneText(R"(, "voxels": { "depth": 11 })")),
             Equals("inline.json: voxels.depth: got 11, expected an integer in 4..10"));
  CHECK_THAT(parseError(sceneText(R"(, "voxels": { "depth": 3 })")),
             Contains("voxels.depth: got 3"));
  CHECK_THAT(parseError(sceneText(R"(, "voxels": { "depth": 6.5 })")),
             Contains("voxels.depth: got 6.5, expected an integer"));
}

TEST_CASE("scene file: voxel bounds with min >= max", "[cpu][scene]") {
  CHECK_THAT(
      parseError(sceneText(R"(, "voxels": { "bounds": { "min": [0, 0, 0], "max": [1, 0, 1] } })")),
      Contains("inline.json: voxels.bounds: min [0,0,0] is not below max [1,0,1] on axis "
               "y, expected min < max on every axis"));
}

TEST_CASE("scene file: other values out of range", "[cpu][scene]") {
  CHECK_THAT(parseError(R"({ "materials": { "w": { "roughness": 2 } }, "meshes": [] })"),
             Contains("inline.json: materials.w.roughness: got 2, expected a number in [0, 1]"));
  CHECK_THAT(parseError(sceneText(R"(, "camera": { "position": [0, 0, 1], "target": [0, 0, 1] })")),
             Contains("inline.json: camera: position and target are equal"));
  CHECK_THAT(parseError(sceneText("", R"(, "transform": { "scale": 0 })")),
             Contains("meshes[0].transform.scale: got 0, expected non-zero scale factors"));
  CHECK_THAT(parseError(sceneText(
                 "", R"(, "transform": { "rotate": { "axis": [0, 0, 0], "degrees": 5 } })")),
             Contains("meshes[0].transform.rotate: the rotation axis is zero"));
  CHECK_THAT(parseError(R"({ "meshes": [] })"),
             Contains("inline.json: meshes: the mesh list is empty"));
  CHECK_THAT(parseError(R"({ "materials": {} })"),
             Contains("inline.json: top level: the key \"meshes\" is missing"));
}

TEST_CASE("scene file: a missing scene file or mesh file", "[cpu][scene]") {
  const auto path = kData / "no_such_scene.json";
  CHECK_THAT(errorOf([&] { svo::loadSceneFile(path); }), Equals(path.string() + ": no such file"));
  CHECK_THAT(errorOf([&] { svo::loadScene(path); }), Equals(path.string() + ": no such file"));
  const std::string message = errorOf([] { svo::loadSceneFile(kData / "missing_mesh_file.json"); });
  CHECK_THAT(message, Contains("missing_mesh_file.json: meshes[0]: "));
  CHECK_THAT(message, Contains("no_such_mesh.obj: no such file"));
}

TEST_CASE("scene file: zero-area inline triangles are skipped; none left is an error",
          "[cpu][scene]") {
  const svo::Scene scene = svo::parseSceneFile(R"({ "materials": { "w": {} },
    "meshes": [ { "name": "q", "material": "w",
                  "quads": [ [[0,0,0], [1,0,0], [1,0,0], [0,1,0]] ] } ] })",
                                               kData, "inline.json");
  CHECK(scene.triangleCount() == 1);
  CHECK(scene.stats.degenerateTrianglesSkipped == 1);
  REQUIRE(scene.stats.warnings.size() == 1);
  CHECK_THAT(scene.stats.warnings[0], Contains("inline.json: skipped 1 zero-area"));
  CHECK_THAT(parseError(R"({ "materials": { "w": {} },
    "meshes": [ { "name": "t", "material": "w", "triangles": [ [[0,0,0], [1,1,1], [2,2,2]] ] } ] })"),
             Equals("inline.json: the scene has no triangles"));
}
