// Scene triangles, materials and textures uploaded for drawing: one vertex buffer of
// world-space triangles sorted by material, and one draw range per material.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "gl/Handles.h"
#include "scene/Scene.h"
#include "scene/TriangleSoup.h"

namespace svo {

struct GpuVertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv;
};
static_assert(sizeof(GpuVertex) == 32, "GpuVertex is tightly packed");

struct DrawRange {
  std::uint32_t material = 0;
  std::uint32_t firstVertex = 0;
  std::uint32_t vertexCount = 0;
};

class GpuGeometry {
 public:
  GpuGeometry(const Scene& scene, const TriangleSoup& soup);

  [[nodiscard]] const gl::VertexArray& vertexArray() const { return vao_; }
  // GpuVertex[3 * triangles], also read as a shader storage buffer (8 floats per vertex).
  [[nodiscard]] const gl::Buffer& vertexBuffer() const { return vertices_; }
  [[nodiscard]] const std::vector<DrawRange>& ranges() const { return ranges_; }
  [[nodiscard]] const std::vector<Material>& materials() const { return materials_; }
  // The albedo texture of a material (a 1x1 white texture when it has none).
  [[nodiscard]] const gl::Texture& albedoTexture(std::uint32_t material) const;
  [[nodiscard]] bool hasTexture(std::uint32_t material) const;
  [[nodiscard]] std::size_t triangleCount() const { return triangles_; }
  [[nodiscard]] std::size_t bytes() const { return vertices_.size(); }

 private:
  gl::Buffer vertices_;
  gl::VertexArray vao_;
  std::vector<DrawRange> ranges_;
  std::vector<Material> materials_;
  std::vector<gl::Texture> textures_;
  gl::Texture white_;
  std::size_t triangles_ = 0;
};

}  // namespace svo
