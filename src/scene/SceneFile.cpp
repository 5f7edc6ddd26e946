// The JSON scene file (docs/scene-format.md): meshes from OBJ/glTF files or inline quads and
// triangles, named materials, a camera, lights and voxel settings. Unknown keys are errors.
#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "scene/JsonNode.h"
#include "scene/SceneFileParts.h"
#include "scene/SceneLoader.h"
#include "scene/Validate.h"

namespace svo {

namespace fs = std::filesystem;
using detail::JsonNode;

namespace {

// nlohmann's "[json.exception.parse_error.101] parse error at line 3, column 5: syntax
// error ..." becomes "<file>: line 3, column 5 (byte 42): syntax error ...".
[[noreturn]] void throwParseError(const nlohmann::json::parse_error& e, const std::string& text,
                                  const std::string& name) {
  std::size_t line = 1;
  std::size_t column = 0;
  const std::size_t end = std::min<std::size_t>(e.byte, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 0;
    } else {
      ++column;
    }
  }
  std::string what = e.what();
  if (const std::size_t at = what.find(": ", what.find("parse error")); at != std::string::npos) {
    what = what.substr(at + 2);
  }
  const std::string where = "line " + std::to_string(line) + ", column " + std::to_string(column) +
                            " (byte " + std::to_string(e.byte) + ")";
  detail::throwError(name, where, what,
                     what.find("expected") == std::string::npos ? "valid JSON" : "");
}

// Where `text` first contains `token`, as "line L, column C"; "" when it does not.
std::string positionOf(const std::string& text, const std::string& token) {
  const std::size_t at = token.empty() ? std::string::npos : text.find(token);
  if (at == std::string::npos) return "";
  const std::size_t lineStart = text.rfind('\n', at);
  const std::size_t column = lineStart == std::string::npos ? at + 1 : at - lineStart;
  const auto line =
      1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Other parser errors, e.g. "[json.exception.out_of_range.406] number overflow parsing
// '1e999'", have no position; the quoted token is looked up in the text instead.
[[noreturn]] void throwOtherJsonError(const nlohmann::json::exception& e, const std::string& text,
                                      const std::string& name) {
  std::string what = e.what();
  if (what.rfind("[json.exception.", 0) == 0 && what.find("] ") != std::string::npos) {
    what = what.substr(what.find("] ") + 2);
  }
  std::string token;
  if (const std::size_t open = what.find('\''); open != std::string::npos) {
    const std::size_t close = what.find('\'', open + 1);
    if (close != std::string::npos) token = what.substr(open + 1, close - open - 1);
  }
  detail::throwError(name, positionOf(text, token), what, "valid JSON with finite numbers");
}

struct Parser {
  const std::string& name;
  fs::path baseDir;
  Scene& scene;
  std::map<std::string, std::uint32_t> materialIndex;

  std::uint32_t material(const JsonNode& node) const {
    const std::string wanted = node.asString();
    const auto it = materialIndex.find(wanted);
    if (it == materialIndex.end()) {
      std::string known;
      for (const auto& [key, unused] : materialIndex)
        known += (known.empty() ? "\"" : ", \"") + key + "\"";
      node.fail("unknown material \"" + wanted + "\"",
                known.empty() ? "a material defined under \"materials\" (there are none)"
                              : "one of " + known);
    }
    return it->second;
  }

  void materials(const JsonNode& node) {
    node.expectObject("an object of name -> material");
    for (const auto& [key, value] : node.members()) {
      materialIndex[key] = static_cast<std::uint32_t>(scene.materials.size());
      scene.materials.push_back(detail::parseMaterial(value, key, baseDir, scene));
    }
  }

  // Inline geometry: quads (triangles 0-1-2 and 0-2-3) and triangles, no shared vertices.
  Mesh inlineMesh(const JsonNode& node, const std::string& meshName) const {
    Mesh mesh;
    mesh.name = meshName;
    const auto addPolygons = [&](const char* key, std::size_t corners) {
      const auto list = node.find(key);
      if (!list) return;
      const std::string shape = corners == 4 ? "quad" : "triangle";
      for (const JsonNode& polygon : list->items("an array of " + shape + "s, each an array of " +
                                                 std::to_string(corners) + " vertices [x, y, z]")) {
        const std::vector<JsonNode> vertices = polygon.items(
            "a " + shape + ": an array of " + std::to_string(corners) + " vertices [x, y, z]",
            corners);
        const auto first = static_cast<std::uint32_t>(mesh.positions.size());
        for (const JsonNode& v : vertices) mesh.positions.push_back(v.asVec3());
        for (std::uint32_t k = 1; k + 1 < corners; ++k) {
          mesh.indices.insert(mesh.indices.end(), {first, first + k, first + k + 1});
        }
      }
    };
    addPolygons("quads", 4);
    addPolygons("triangles", 3);
    if (mesh.indices.empty()) node.fail("the mesh has no quads or triangles", "at least one");
    const auto m = node.find("material");
    if (!m) node.fail("inline geometry without a \"material\"", "a material name");
    mesh.materials.assign(mesh.triangleCount(), material(*m));
    return mesh;
  }

  // Moves textures into the scene, reusing one already there with the same path; returns
  // the scene index of each.
  std::vector<int> mergeTextures(std::vector<Texture>& textures) {
    std::vector<int> index;
    for (Texture& t : textures) {
      const auto same = std::find_if(scene.textures.begin(), scene.textures.end(),
                                     [&](const Texture& u) { return u.path == t.path; });
      if (same != scene.textures.end()) {
        index.push_back(static_cast<int>(same - scene.textures.begin()));
      } else {
        scene.textures.push_back(std::move(t));
        index.push_back(static_cast<int>(scene.textures.size() - 1));
      }
    }
    return index;
  }

  // Appends the meshes of an OBJ or glTF file, with their materials unless the entry names
  // one material for all of them (`material` key).
  void fileMeshes(const JsonNode& node, const std::string& meshName, const glm::mat4& transform,
                  bool dynamic) {
    const JsonNode fileNode = node.get("file");
    const std::string relative = fileNode.asString();
    std::string ext = fs::path(relative).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext != ".obj" && ext != ".gltf" && ext != ".glb") {
      fileNode.fail("\"" + relative + "\" is not a mesh file", "an .obj, .gltf or .glb path");
    }
    const bool overridden = node.has("material");
    const std::uint32_t overrideMaterial = overridden ? material(node.get("material")) : 0u;
    Scene sub;
    try {
      sub = ext == ".obj" ? loadObj(baseDir / relative) : loadGltf(baseDir / relative);
    } catch (const SceneError& e) {
      throw SceneError(name + ": " + node.where() + ": " + e.what());
    }
    const auto materialBase = static_cast<std::uint32_t>(scene.materials.size());
    if (!overridden) {
      const std::vector<int> textureIndex = mergeTextures(sub.textures);
      for (Material& m : sub.materials) {
        if (m.texture >= 0) m.texture = textureIndex[static_cast<std::size_t>(m.texture)];
        scene.materials.push_back(std::move(m));
      }
    }
    for (Mesh& mesh : sub.meshes) {
      mesh.name = meshName + "/" + mesh.name;
      mesh.transform = transform * mesh.transform;
      mesh.dynamic = dynamic;
      for (std::uint32_t& m : mesh.materials) m = overridden ? overrideMaterial : m + materialBase;
      scene.meshes.push_back(std::move(mesh));
    }
    scene.stats.degenerateTrianglesSkipped += sub.stats.degenerateTrianglesSkipped;
    for (std::string& w : sub.stats.warnings) scene.stats.warnings.push_back(std::move(w));
  }

  void meshes(const JsonNode& node) {
    const std::vector<JsonNode> list = node.items("an array of mesh objects");
    if (list.empty()) node.fail("the mesh list is empty", "at least one mesh");
    std::set<std::string> names;
    for (const JsonNode& m : list) {
      m.allowKeys({"name", "file", "quads", "triangles", "material", "transform", "dynamic"});
      const std::string meshName = m.get("name").asString();
      if (!names.insert(meshName).second) {
        m.get("name").fail("the name \"" + meshName + "\" is used twice", "unique mesh names");
      }
      const glm::mat4 transform =
          m.has("transform") ? detail::parseTransform(m.get("transform")) : glm::mat4(1.0f);
      const bool dynamic = m.has("dynamic") && m.get("dynamic").asBool();
      const bool inlineGeometry = m.has("quads") || m.has("triangles");
      if (m.has("file") == inlineGeometry) {
        m.fail(inlineGeometry ? "both \"file\" and inline geometry" : "no geometry",
               "either \"file\" or \"quads\"/\"triangles\"");
      }
      if (!inlineGeometry) {
        fileMeshes(m, meshName, transform, dynamic);
        continue;
      }
      Mesh mesh = inlineMesh(m, meshName);
      mesh.transform = transform;
      mesh.dynamic = dynamic;
      const std::size_t index = scene.meshes.size();
      detail::checkMesh(mesh, name, m.where(), scene.materials.size());
      scene.meshes.push_back(std::move(mesh));
      inlineMeshes.push_back(index);
    }
  }

  std::vector<std::size_t> inlineMeshes;  // indices in scene.meshes
};

}  // namespace

Scene parseSceneFile(const std::string& json, const fs::path& baseDir, const std::string& name) {
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(json);
  } catch (const nlohmann::json::parse_error& e) {
    throwParseError(e, json, name);
  } catch (const nlohmann::json::exception& e) {
    throwOtherJsonError(e, json, name);
  }

  Scene scene;
  scene.source = name;
  const JsonNode root(document, "", name);
  root.allowKeys({"description", "units", "materials", "meshes", "camera", "lights", "voxels"});
  if (auto d = root.find("description")) (void)d->asString();
  if (auto u = root.find("units")) (void)u->asString();

  Parser parser{name, baseDir, scene, {}, {}};
  if (auto m = root.find("materials")) parser.materials(*m);
  parser.meshes(root.get("meshes"));
  if (auto c = root.find("camera")) scene.camera = detail::parseCamera(*c);
  if (auto l = root.find("lights")) {
    for (const JsonNode& light : l->items("an array of light objects")) {
      scene.lights.push_back(detail::parseLight(light));
    }
  }
  if (auto v = root.find("voxels")) scene.voxels = detail::parseVoxels(*v);

  // Zero-area triangles of inline meshes; meshes from files were cleaned by their loader.
  std::size_t skipped = 0;
  for (std::size_t index : parser.inlineMeshes) {
    skipped += detail::removeDegenerateTriangles(scene.meshes[index]);
  }
  if (skipped > 0) {
    scene.stats.degenerateTrianglesSkipped += skipped;
    scene.stats.warnings.push_back(name + ": skipped " + std::to_string(skipped) +
                                   " zero-area inline triangle" + (skipped == 1 ? "" : "s"));
    std::erase_if(scene.meshes, [](const Mesh& mesh) { return mesh.triangleCount() == 0; });
  }
  detail::finishScene(scene, name);
  return scene;
}

Scene loadSceneFile(const fs::path& path) {
  const std::string text = detail::readFile(path);
  Scene scene = parseSceneFile(text, path.parent_path(), path.string());
  scene.source = path.string();
  return scene;
}

}  // namespace svo
