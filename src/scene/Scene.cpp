#include "scene/Scene.h"

namespace svo {

std::size_t Scene::triangleCount() const {
  std::size_t count = 0;
  for (const Mesh& mesh : meshes) count += mesh.triangleCount();
  return count;
}

// The bounds of the vertices the triangles use, each through its mesh's transform.
Bounds Scene::worldBounds() const {
  Bounds bounds;
  for (const Mesh& mesh : meshes) {
    std::vector<bool> used(mesh.positions.size(), false);
    for (std::uint32_t index : mesh.indices) {
      if (index < used.size()) used[index] = true;
    }
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      if (used[i]) bounds.extend(glm::vec3(mesh.transform * glm::vec4(mesh.positions[i], 1.0f)));
    }
  }
  return bounds;
}

}  // namespace svo
