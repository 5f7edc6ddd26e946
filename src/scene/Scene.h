// The in-memory scene: meshes with transforms and a static/dynamic flag, materials,
// textures, a camera, lights and voxel settings. Loaders (OBJ/MTL, glTF 2.0, the JSON
// scene file) fill it; nothing here touches OpenGL.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace svo {

struct Bounds {
  glm::vec3 min{std::numeric_limits<float>::max()};
  glm::vec3 max{-std::numeric_limits<float>::max()};

  void extend(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void extend(const Bounds& b) {
    if (!b.empty()) {
      extend(b.min);
      extend(b.max);
    }
  }
  [[nodiscard]] bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  [[nodiscard]] glm::vec3 size() const { return empty() ? glm::vec3(0.0f) : max - min; }
  [[nodiscard]] glm::vec3 center() const { return 0.5f * (min + max); }
};

// RGBA8 texels as stored in the file (sRGB-encoded colour), rows top to bottom.
struct Texture {
  std::string path;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

struct Material {
  std::string name;
  glm::vec3 albedo{0.8f};     // linear diffuse reflectance
  int texture = -1;           // index into Scene::textures, or -1; multiplies albedo
  glm::vec3 emission{0.0f};   // linear emitted radiance (W / (sr m^2), relative units)
  float specular = 0.0f;      // specular reflectance at normal incidence
  float roughness = 1.0f;     // perceptual roughness in [0, 1]
};

struct Mesh {
  std::string name;
  std::vector<glm::vec3> positions;     // object space
  std::vector<glm::vec3> normals;       // per vertex, empty when the file has none
  std::vector<glm::vec2> uvs;           // per vertex, empty when the file has none; v = 0 is
                                        // the texture's top row (glTF; OBJ's v is flipped)
  std::vector<std::uint32_t> indices;   // three per triangle
  std::vector<std::uint32_t> materials; // one material index per triangle
  glm::mat4 transform{1.0f};            // object to world
  bool dynamic = false;                 // voxelized every frame when true

  [[nodiscard]] std::size_t triangleCount() const { return indices.size() / 3; }
};

struct Camera {
  glm::vec3 position{0.0f, 0.0f, 3.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovYDegrees = 45.0f;
  float nearPlane = 0.01f;
  float farPlane = 100.0f;
};

enum class LightType { Point, Spot, Directional };

// Units: point and spot intensity in W/sr (radiant intensity), directional in W/m^2
// (irradiance at normal incidence). `color` is a linear RGB tint with max component 1.
struct Light {
  LightType type = LightType::Point;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  glm::vec3 position{0.0f};
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // spot and directional: the way the light travels
  float innerAngleDegrees = 30.0f;         // spot: full intensity inside this half-angle
  float outerAngleDegrees = 45.0f;         // spot: no light outside this half-angle
  bool operator==(const Light&) const = default;
};

struct VoxelSettings {
  std::optional<Bounds> bounds;  // world-space grid bounds; made cubic by the grid
  int depth = 6;                 // octree depth D: the grid has 2^D voxels per axis
};

// What the loaders met on the way: counts and warnings a user should see.
struct LoadStats {
  std::size_t trianglesLoaded = 0;
  std::size_t degenerateTrianglesSkipped = 0;  // zero area triangles, dropped at load
  std::vector<std::string> warnings;           // e.g. a missing texture, with the file named
};

struct Scene {
  std::string source;  // the file it came from, or "<default>"
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::optional<Camera> camera;
  std::vector<Light> lights;
  VoxelSettings voxels;
  LoadStats stats;

  [[nodiscard]] std::size_t triangleCount() const;
  [[nodiscard]] Bounds worldBounds() const;  // of all meshes, after their transforms
};

}  // namespace svo
