// Wavefront OBJ/MTL through tinyobjloader: one Mesh per OBJ shape, MTL materials mapped to
// Material (Kd, map_Kd, Ke, Ks, Ns), a default material for faces without one.
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <type_traits>
#include <unordered_map>

#include "scene/SceneLoader.h"
#include "scene/TextureLoader.h"
#include "scene/Validate.h"

// svo_core links tinyobjloader::tinyobjloader, the single precision build (the _double
// target is the one compiled with TINYOBJLOADER_USE_DOUBLE); the header must agree.
static_assert(std::is_same_v<tinyobj::real_t, float>,
              "tinyobjloader::tinyobjloader is built with float real_t");

namespace svo {

namespace fs = std::filesystem;
using detail::throwError;

namespace {

void checkMtlLines(const std::string& text, const std::string& file);

// Reads .mtl files next to the OBJ and remembers which file each material came from, so
// that texture paths resolve relative to their own .mtl file.
class MtlReader : public tinyobj::MaterialReader {
 public:
  MtlReader(fs::path objDir, std::string objFile)
      : objDir_(std::move(objDir)), objFile_(std::move(objFile)) {}

  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* names, std::string* warn, std::string* err) override {
    const fs::path path = (objDir_ / name).lexically_normal();
    std::ifstream in(path);
    if (!in) {
      *warn += objFile_ + ": material library \"" + path.string() +
               "\" not found, faces use the default material\n";
      return false;
    }
    std::ostringstream text;
    text << in.rdbuf();
    checkMtlLines(text.str(), path.string());
    std::istringstream mtl(text.str());
    tinyobj::LoadMtl(names, materials, &mtl, warn, err);
    files.resize(materials->size(), path);
    return true;
  }

  std::vector<fs::path> files;  // the .mtl file of each material

 private:
  fs::path objDir_;
  std::string objFile_;
};

// tinyobjloader reads "nan", "inf" and other non-numbers as 0 without a word, so vertex
// lines are checked here first: three finite numbers after "v".
void checkVertexLines(const std::string& text, const std::string& file) {
  std::size_t lineNumber = 0;
  std::size_t vertexNumber = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    ++lineNumber;
    std::size_t i = start;
    while (i < end && (text[i] == ' ' || text[i] == '\t')) ++i;
    if (end - i >= 2 && text[i] == 'v' && (text[i + 1] == ' ' || text[i + 1] == '\t')) {
      ++vertexNumber;
      std::istringstream fields(text.substr(i + 2, end - i - 2));
      const std::string where = "line " + std::to_string(lineNumber);
      for (int k = 0; k < 3; ++k) {
        std::string token;
        if (!(fields >> token)) {
          throwError(file, where,
                     "vertex " + std::to_string(vertexNumber) + " has " + std::to_string(k) +
                         " coordinates",
                     "3 numbers after \"v\"");
        }
        char* stop = nullptr;
        const double value = std::strtod(token.c_str(), &stop);
        if (stop == token.c_str() || *stop != '\0') {
          throwError(file, where,
                     "vertex " + std::to_string(vertexNumber) + " coordinate \"" + token +
                         "\" is not a number",
                     "3 finite numbers after \"v\"");
        }
        if (!std::isfinite(value) || !std::isfinite(static_cast<float>(value))) {
          throwError(file, where,
                     "vertex " + std::to_string(vertexNumber) + " has a non-finite coordinate \"" +
                         token + "\"",
                     "finite numbers");
        }
      }
    }
    start = end + 1;
  }
}

// tinyobjloader wraps an index that does not fit an int (1e20 reads as some small vertex) and
// reads "NaN" in a material as 0, so face and material lines are checked here first too.
// Face, line and point elements: each "v", "v/t", "v//n" or "v/t/n" part an integer of at most
// kMaxObjIndex in magnitude.
constexpr long long kMaxObjIndex = 2147483647LL;

void checkIndexLines(const std::string& text, const std::string& file) {
  std::size_t lineNumber = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    ++lineNumber;
    std::size_t i = start;
    while (i < end && (text[i] == ' ' || text[i] == '\t')) ++i;
    const char kind = i < end ? text[i] : '\0';
    if (end - i >= 2 && (kind == 'f' || kind == 'l' || kind == 'p') &&
        (text[i + 1] == ' ' || text[i + 1] == '\t')) {
      std::istringstream fields(text.substr(i + 2, end - i - 2));
      const std::string where = "line " + std::to_string(lineNumber);
      for (std::string token; fields >> token;) {
        if (token[0] == '#') break;
        std::size_t p = 0;
        while (p <= token.size()) {
          std::size_t q = token.find('/', p);
          if (q == std::string::npos) q = token.size();
          const std::string part = token.substr(p, q - p);
          if (!part.empty()) {
            std::size_t digits = part[0] == '-' || part[0] == '+' ? 1 : 0;
            const bool integer = digits < part.size() &&
                                 part.find_first_not_of("0123456789", digits) == std::string::npos;
            const bool fits = integer && part.size() - digits <= 10 &&
                              std::llabs(std::atoll(part.c_str())) <= kMaxObjIndex;
            // (0 and other malformed faces are left to tinyobjloader's own message.)
            if (!integer || !fits) {
              throwError(file, where,
                         std::string(integer ? "index " : "index \"") + part +
                             (integer ? "" : "\"") + " in \"" + token + "\" is " +
                             (!integer ? "not an integer" : "out of range"),
                         "a non-zero integer index of magnitude at most " +
                             std::to_string(kMaxObjIndex));
            }
          }
          p = q + 1;
        }
      }
    }
    start = end + 1;
  }
}

// MTL lines whose values tinyobjloader reads as numbers: each must be finite ("Kd NaN" and
// "Kd inf" are errors, not black). Colours take 1 or 3 numbers, the rest one.
void checkMtlLines(const std::string& text, const std::string& file) {
  static const std::map<std::string, int> numeric{
      {"Ka", 3}, {"Kd", 3}, {"Ks", 3}, {"Ke", 3}, {"Kt", 3}, {"Tf", 3}, {"Ns", 1},
      {"Ni", 1}, {"d", 1},  {"Tr", 1}, {"Pr", 1}, {"Pm", 1}, {"Ps", 1}, {"Pc", 1},
      {"Pcr", 1}, {"aniso", 1}, {"anisor", 1}, {"illum", 1}};
  std::istringstream in(text);
  std::size_t lineNumber = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNumber;
    std::istringstream fields(line);
    std::string key;
    if (!(fields >> key)) continue;
    const auto it = numeric.find(key);
    if (it == numeric.end()) continue;
    const std::string where = "line " + std::to_string(lineNumber);
    int count = 0;
    for (std::string token; fields >> token && token[0] != '#'; ++count) {
      if (count == 0 && it->second == 3 && (token == "spectral" || token == "xyz")) break;
      if (token.size() > 1 && token[0] == '-' && std::isalpha(static_cast<unsigned char>(token[1]))) {
        --count;  // an option such as "d -halo 0.5"
        continue;
      }
      char* stop = nullptr;
      const double value = std::strtod(token.c_str(), &stop);
      if (stop == token.c_str() || *stop != '\0' || !std::isfinite(value) ||
          !std::isfinite(static_cast<float>(value))) {
        throwError(file, where, key + " value \"" + token + "\" is not a finite number",
                   it->second == 3 ? key + " r g b: finite numbers" : key + " n: a finite number");
      }
    }
  }
}

// "... line 6.)" -> "line 6", for tinyobjloader's messages.
std::string lineOf(const std::string& message) {
  static const std::regex pattern("line ([0-9]+)");
  std::smatch match;
  return std::regex_search(message, match, pattern) ? "line " + match[1].str() : std::string();
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

float luminance(const tinyobj::real_t c[3]) {
  return 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2];
}

glm::vec3 toVec3(const tinyobj::real_t c[3]) {
  return glm::vec3(c[0], c[1], c[2]);
}

Material convertMaterial(const tinyobj::material_t& m, const fs::path& mtlFile, Scene& scene) {
  Material material;
  material.name = m.name;
  const std::string owner = mtlFile.string() + ": material \"" + m.name + "\"";
  for (const auto* c : {m.diffuse, m.emission, m.specular}) {
    if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2])) {
      throwError(mtlFile.string(), "material \"" + m.name + "\"", "a colour is not finite",
                 "finite Kd, Ks and Ke");
    }
  }
  material.albedo = glm::clamp(toVec3(m.diffuse), 0.0f, 1.0f);
  material.emission = glm::max(toVec3(m.emission), glm::vec3(0.0f));
  material.specular = std::clamp(luminance(m.specular), 0.0f, 1.0f);
  const float shininess = std::isfinite(m.shininess) ? std::max(m.shininess, 0.0f) : 0.0f;
  material.roughness = std::clamp(std::sqrt(2.0f / (shininess + 2.0f)), 0.0f, 1.0f);
  if (!m.diffuse_texname.empty()) {
    std::string name = m.diffuse_texname;
    std::replace(name.begin(), name.end(), '\\', '/');
    material.texture = detail::addTextureFile(scene, mtlFile.parent_path() / name, owner);
  }
  return material;
}

struct CornerKey {
  int v, n, t;
  bool operator==(const CornerKey&) const = default;
};

struct CornerHash {
  std::size_t operator()(const CornerKey& k) const {
    const auto h = [](int x) { return std::hash<int>()(x); };
    return h(k.v) ^ (h(k.n) * 0x9e3779b97f4a7c15ull) ^ (h(k.t) * 0xc2b2ae3d27d4eb4full);
  }
};

void checkIndex(int index, std::size_t count, const std::string& file, const std::string& where,
                const char* what, std::size_t face) {
  if (index < 0 || static_cast<std::size_t>(index) >= count) {
    throwError(file, where,
               "face " + std::to_string(face) + " uses " + what + " " +
                   std::to_string(static_cast<long long>(index) + 1),
               std::string("a ") + what + " between 1 and " + std::to_string(count));
  }
}

Mesh convertShape(const tinyobj::shape_t& shape, std::size_t shapeIndex,
                  const tinyobj::attrib_t& attrib, std::uint32_t defaultMaterial,
                  std::size_t materialCount, const std::string& file) {
  Mesh mesh;
  mesh.name = shape.name.empty() ? "shape" + std::to_string(shapeIndex) : shape.name;
  const std::string where = "shape \"" + mesh.name + "\"";
  const std::size_t vertexCount = attrib.vertices.size() / 3;
  const std::size_t normalCount = attrib.normals.size() / 3;
  const std::size_t uvCount = attrib.texcoords.size() / 2;
  const auto& corners = shape.mesh.indices;
  const bool hasNormals = std::any_of(corners.begin(), corners.end(),
                                      [](const auto& c) { return c.normal_index >= 0; });
  const bool hasUvs = std::any_of(corners.begin(), corners.end(),
                                  [](const auto& c) { return c.texcoord_index >= 0; });

  std::unordered_map<CornerKey, std::uint32_t, CornerHash> vertexOf;
  std::size_t offset = 0;
  for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
    const std::size_t n = shape.mesh.num_face_vertices[f];
    if (offset + n > corners.size()) {
      throwError(file, where, "face " + std::to_string(f) + " runs past the index list",
                 "consistent face data");
    }
    if (n != 3) {  // tinyobjloader triangulates; anything else is skipped
      offset += n;
      continue;
    }
    for (std::size_t k = 0; k < 3; ++k) {
      const tinyobj::index_t& c = corners[offset + k];
      checkIndex(c.vertex_index, vertexCount, file, where, "vertex", f);
      if (c.normal_index >= 0) checkIndex(c.normal_index, normalCount, file, where, "normal", f);
      if (c.texcoord_index >= 0) {
        checkIndex(c.texcoord_index, uvCount, file, where, "texture coordinate", f);
      }
      const CornerKey key{c.vertex_index, c.normal_index, c.texcoord_index};
      auto [it, inserted] =
          vertexOf.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
      if (inserted) {
        const auto v = static_cast<std::size_t>(c.vertex_index);
        mesh.positions.emplace_back(attrib.vertices[3 * v], attrib.vertices[3 * v + 1],
                                    attrib.vertices[3 * v + 2]);
        if (hasNormals) {
          glm::vec3 normal(0.0f);  // zero: flatten() uses the face normal
          if (c.normal_index >= 0) {
            const auto i = static_cast<std::size_t>(c.normal_index);
            normal = glm::vec3(attrib.normals[3 * i], attrib.normals[3 * i + 1],
                               attrib.normals[3 * i + 2]);
          }
          mesh.normals.push_back(normal);
        }
        if (hasUvs) {
          glm::vec2 uv(0.0f);
          if (c.texcoord_index >= 0) {
            const auto i = static_cast<std::size_t>(c.texcoord_index);
            // OBJ puts v = 0 at the image's bottom; svo uses the glTF convention (top).
            uv = glm::vec2(attrib.texcoords[2 * i], 1.0f - attrib.texcoords[2 * i + 1]);
          }
          mesh.uvs.push_back(uv);
        }
      }
      mesh.indices.push_back(it->second);
    }
    const int id = f < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f] : -1;
    mesh.materials.push_back(id >= 0 && static_cast<std::size_t>(id) < materialCount
                                 ? static_cast<std::uint32_t>(id)
                                 : defaultMaterial);
    offset += n;
  }
  return mesh;
}

}  // namespace

Scene loadObj(const fs::path& path) {
  const std::string file = path.string();
  const std::string text = detail::readFile(path);
  checkVertexLines(text, file);
  checkIndexLines(text, file);

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> objMaterials;
  std::string warn;
  std::string err;
  MtlReader mtlReader(path.parent_path(), file);
  std::istringstream in(text);
  bool ok = false;
  try {
    ok = tinyobj::LoadObj(&attrib, &shapes, &objMaterials, &warn, &err, &in, &mtlReader,
                          /*triangulate=*/true, /*default_vcols_fallback=*/false);
  } catch (const SceneError&) {  // from checkMtlLines, through tinyobjloader
    throw;
  } catch (const std::exception& e) {  // e.g. std::bad_alloc
    throwError(file, "", std::string("tinyobjloader failed: ") + e.what(), "a valid OBJ file");
  }
  if (!ok || !err.empty()) {
    const std::vector<std::string> lines = splitLines(err.empty() ? warn : err);
    const std::string first = lines.empty() ? "tinyobjloader failed" : lines.front();
    throwError(file, lineOf(first), first, "a valid OBJ file");
  }

  Scene scene;
  scene.source = file;
  for (const std::string& line : splitLines(warn)) {
    if (line.find("out of bounds") != std::string::npos) {
      throwError(file, lineOf(line), "a face index is out of range (" + line + ")",
                 "indices between 1 and the number of vertices");
    }
    scene.stats.warnings.push_back(line.rfind(file, 0) == 0 ? line : file + ": " + line);
  }

  for (std::size_t i = 0; i < objMaterials.size(); ++i) {
    const fs::path mtlFile = i < mtlReader.files.size() ? mtlReader.files[i] : path;
    scene.materials.push_back(convertMaterial(objMaterials[i], mtlFile, scene));
  }
  const auto defaultMaterial = static_cast<std::uint32_t>(scene.materials.size());
  bool defaultUsed = false;
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    Mesh mesh = convertShape(shapes[s], s, attrib, defaultMaterial, objMaterials.size(), file);
    defaultUsed = defaultUsed || std::find(mesh.materials.begin(), mesh.materials.end(),
                                           defaultMaterial) != mesh.materials.end();
    scene.meshes.push_back(std::move(mesh));
  }
  if (defaultUsed) {
    Material fallback;
    fallback.name = "default";
    scene.materials.push_back(fallback);
  }
  detail::cleanMeshes(scene, 0, file);
  detail::finishScene(scene, file);
  return scene;
}

}  // namespace svo
