// glTF 2.0 (.gltf and .glb) through tinygltf: every TRIANGLES primitive of every mesh a
// node of the scene uses becomes one Mesh, with the node hierarchy baked into its transform.
#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <exception>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "scene/GltfAccessors.h"
#include "scene/SceneLoader.h"
#include "scene/TextureLoader.h"
#include "scene/Validate.h"

namespace svo {

namespace fs = std::filesystem;
using detail::throwError;

namespace {

glm::mat4 localTransform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    float m[16];
    for (int i = 0; i < 16; ++i)
      m[i] = static_cast<float>(node.matrix[static_cast<std::size_t>(i)]);
    return glm::make_mat4(m);  // column major, as glTF stores it
  }
  glm::mat4 t(1.0f);
  if (node.translation.size() == 3) {
    t = glm::translate(
        t, glm::vec3(glm::dvec3(node.translation[0], node.translation[1], node.translation[2])));
  }
  if (node.rotation.size() == 4) {  // x, y, z, w
    const glm::quat q(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                      static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]));
    t = t * glm::mat4_cast(glm::normalize(q));
  }
  if (node.scale.size() == 3) {
    t = glm::scale(t, glm::vec3(glm::dvec3(node.scale[0], node.scale[1], node.scale[2])));
  }
  return t;
}

class GltfConverter {
 public:
  GltfConverter(const tinygltf::Model& model, std::string file, Scene& scene)
      : model_(model),
        file_(std::move(file)),
        scene_(scene),
        imageTexture_(model.images.size(), kNotLoaded) {}

  void convertMaterials() {
    for (std::size_t i = 0; i < model_.materials.size(); ++i) {
      scene_.materials.push_back(convertMaterial(model_.materials[i], i));
    }
  }

  void convertScene() {
    std::vector<int> roots;
    if (!model_.scenes.empty()) {
      const std::size_t s =
          model_.defaultScene >= 0 &&
                  static_cast<std::size_t>(model_.defaultScene) < model_.scenes.size()
              ? static_cast<std::size_t>(model_.defaultScene)
              : 0;
      roots = model_.scenes[s].nodes;
    } else {  // no scenes: every node that is nobody's child is a root
      std::vector<bool> isChild(model_.nodes.size(), false);
      for (const tinygltf::Node& node : model_.nodes) {
        for (int c : node.children) {
          if (c >= 0 && static_cast<std::size_t>(c) < isChild.size())
            isChild[static_cast<std::size_t>(c)] = true;
        }
      }
      for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
        if (!isChild[i]) roots.push_back(static_cast<int>(i));
      }
    }
    std::vector<bool> onPath(model_.nodes.size(), false);
    for (int root : roots) visit(root, glm::mat4(1.0f), onPath);
    if (skippedPrimitives_ > 0) {
      scene_.stats.warnings.push_back(file_ + ": skipped " + std::to_string(skippedPrimitives_) +
                                      " primitive(s) that are not TRIANGLES (points, lines, "
                                      "strips or fans)");
    }
  }

 private:
  static constexpr int kNotLoaded = -2;

  void visit(int index, const glm::mat4& parent, std::vector<bool>& onPath) {
    if (index < 0 || static_cast<std::size_t>(index) >= model_.nodes.size()) {
      throwError(file_, "node " + std::to_string(index), "does not exist",
                 "an index below " + std::to_string(model_.nodes.size()));
    }
    const auto i = static_cast<std::size_t>(index);
    if (onPath[i]) {
      throwError(file_, "node " + std::to_string(index), "is its own ancestor",
                 "a node tree without cycles");
    }
    onPath[i] = true;
    const tinygltf::Node& node = model_.nodes[i];
    const glm::mat4 world = parent * localTransform(node);
    if (node.mesh >= 0) addMesh(node.mesh, world);
    for (int child : node.children) visit(child, world, onPath);
    onPath[i] = false;
  }

  void addMesh(int meshIndex, const glm::mat4& transform) {
    if (static_cast<std::size_t>(meshIndex) >= model_.meshes.size()) {
      throwError(file_, "mesh " + std::to_string(meshIndex), "does not exist",
                 "an index below " + std::to_string(model_.meshes.size()));
    }
    const tinygltf::Mesh& gm = model_.meshes[static_cast<std::size_t>(meshIndex)];
    for (std::size_t p = 0; p < gm.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = gm.primitives[p];
      if (prim.mode != -1 && prim.mode != TINYGLTF_MODE_TRIANGLES) {
        ++skippedPrimitives_;
        continue;
      }
      const std::string name = gm.name.empty() ? "mesh" + std::to_string(meshIndex) : gm.name;
      const std::string where =
          "mesh " + std::to_string(meshIndex) + " \"" + name + "\" primitive " + std::to_string(p);
      Mesh mesh;
      mesh.name = gm.primitives.size() == 1 ? name : name + "#" + std::to_string(p);
      mesh.transform = transform;
      const auto position = prim.attributes.find("POSITION");
      if (position == prim.attributes.end()) {
        throwError(file_, where, "no POSITION attribute", "triangles with positions");
      }
      mesh.positions = detail::readVec3(model_, position->second, file_, where);
      if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
        mesh.normals = detail::readVec3(model_, it->second, file_, where);
      }
      if (auto it = prim.attributes.find("TEXCOORD_0"); it != prim.attributes.end()) {
        mesh.uvs = detail::readVec2(model_, it->second, file_, where);
      }
      if (prim.indices >= 0) {
        mesh.indices = detail::readIndices(model_, prim.indices, file_, where);
      } else {
        mesh.indices.resize(mesh.positions.size());
        for (std::size_t i = 0; i < mesh.indices.size(); ++i)
          mesh.indices[i] = static_cast<std::uint32_t>(i);
      }
      if (mesh.indices.size() % 3 != 0) {
        throwError(file_, where, std::to_string(mesh.indices.size()) + " indices",
                   "a multiple of 3 (whole triangles)");
      }
      mesh.materials.assign(mesh.indices.size() / 3, materialIndex(prim.material, where));
      detail::checkMesh(mesh, file_, where, scene_.materials.size());
      scene_.meshes.push_back(std::move(mesh));
    }
  }

  std::uint32_t materialIndex(int material, const std::string& where) {
    if (material < 0) {
      if (!defaultMaterial_) {
        Material fallback;
        fallback.name = "default";
        scene_.materials.push_back(fallback);
        defaultMaterial_ = static_cast<std::uint32_t>(scene_.materials.size() - 1);
      }
      return *defaultMaterial_;
    }
    if (static_cast<std::size_t>(material) >= model_.materials.size()) {
      throwError(file_, where, "material " + std::to_string(material) + " does not exist",
                 "an index below " + std::to_string(model_.materials.size()));
    }
    return static_cast<std::uint32_t>(material);
  }

  Material convertMaterial(const tinygltf::Material& gm, std::size_t index) {
    Material m;
    m.name = gm.name.empty() ? "material" + std::to_string(index) : gm.name;
    const auto& pbr = gm.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() >= 3) {
      m.albedo = glm::clamp(glm::vec3(glm::dvec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1],
                                                 pbr.baseColorFactor[2])),
                            0.0f, 1.0f);
    }
    float strength = 1.0f;
    if (auto it = gm.extensions.find("KHR_materials_emissive_strength");
        it != gm.extensions.end() && it->second.Has("emissiveStrength") &&
        it->second.Get("emissiveStrength").IsNumber()) {
      strength = static_cast<float>(it->second.Get("emissiveStrength").GetNumberAsDouble());
    }
    if (gm.emissiveFactor.size() >= 3) {
      m.emission = strength * glm::vec3(glm::dvec3(gm.emissiveFactor[0], gm.emissiveFactor[1],
                                                   gm.emissiveFactor[2]));
      m.emission = glm::max(m.emission, glm::vec3(0.0f));
    }
    const float metallic = std::clamp(static_cast<float>(pbr.metallicFactor), 0.0f, 1.0f);
    m.roughness = std::clamp(static_cast<float>(pbr.roughnessFactor), 0.0f, 1.0f);
    m.specular = 0.04f + (1.0f - 0.04f) * metallic;
    if (pbr.baseColorTexture.index >= 0) {
      m.texture = texture(pbr.baseColorTexture.index, "material \"" + m.name + "\"");
    }
    return m;
  }

  int texture(int textureIndex, const std::string& owner) {
    if (static_cast<std::size_t>(textureIndex) >= model_.textures.size() ||
        model_.textures[static_cast<std::size_t>(textureIndex)].source < 0 ||
        static_cast<std::size_t>(model_.textures[static_cast<std::size_t>(textureIndex)].source) >=
            model_.images.size()) {
      scene_.stats.warnings.push_back(file_ + ": " + owner + ": texture " +
                                      std::to_string(textureIndex) +
                                      " has no image, using the albedo instead");
      return -1;
    }
    const auto source =
        static_cast<std::size_t>(model_.textures[static_cast<std::size_t>(textureIndex)].source);
    if (imageTexture_[source] != kNotLoaded) {
      if (imageTexture_[source] < 0) {
        scene_.stats.warnings.push_back(file_ + ": " + owner + ": texture image " +
                                        std::to_string(source) +
                                        " could not be loaded, using the albedo instead");
      }
      return imageTexture_[source];
    }
    const tinygltf::Image& image = model_.images[source];
    const std::string label = image.uri.empty() || image.uri.rfind("data:", 0) == 0
                                  ? file_ + "#image" + std::to_string(source)
                                  : (fs::path(file_).parent_path() / image.uri).string();
    Texture t;
    t.path = label;
    t.width = image.width;
    t.height = image.height;
    if (!detail::toRgba8(image.image.data(), image.image.size(), image.width, image.height,
                         image.component, image.bits, t.rgba)) {
      scene_.stats.warnings.push_back(file_ + ": " + owner + ": texture \"" + label +
                                      "\" could not be loaded, using the albedo instead");
      imageTexture_[source] = -1;
      return -1;
    }
    scene_.textures.push_back(std::move(t));
    imageTexture_[source] = static_cast<int>(scene_.textures.size() - 1);
    return imageTexture_[source];
  }

  const tinygltf::Model& model_;
  std::string file_;
  Scene& scene_;
  std::vector<int> imageTexture_;  // scene texture per glTF image, -1 failed, kNotLoaded
  std::optional<std::uint32_t> defaultMaterial_;
  std::size_t skippedPrimitives_ = 0;
};

std::vector<std::string> messageLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

}  // namespace

Scene loadGltf(const fs::path& path) {
  const std::string file = path.string();
  detail::requireFile(path);
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });

  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err;
  std::string warn;
  bool ok = false;
  try {
    ok = ext == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, file)
                       : loader.LoadASCIIFromFile(&model, &err, &warn, file);
  } catch (const std::exception& e) {  // e.g. std::bad_alloc for absurd sizes
    throwError(file, "", std::string("tinygltf failed: ") + e.what(), "a valid glTF 2.0 file");
  }
  if (!ok) {
    const std::vector<std::string> lines = messageLines(err.empty() ? warn : err);
    std::string what = lines.empty() ? "tinygltf could not load it" : lines.front();
    for (std::size_t i = 1; i < lines.size() && i < 4; ++i) what += "; " + lines[i];
    throwError(file, "", what,
               ext == ".glb" ? "a valid binary glTF 2.0 file" : "a valid glTF 2.0 file");
  }

  Scene scene;
  scene.source = file;
  for (const std::string& line : messageLines(warn))
    scene.stats.warnings.push_back(file + ": " + line);
  GltfConverter converter(model, file, scene);
  converter.convertMaterials();
  converter.convertScene();
  detail::cleanMeshes(scene, 0, file);
  detail::finishScene(scene, file);
  return scene;
}

}  // namespace svo
