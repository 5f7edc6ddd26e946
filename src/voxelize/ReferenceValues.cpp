#include "voxelize/ReferenceValues.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "shared/tri_box_overlap.h"
#include "shared/voxel_attributes.h"

namespace svo {
namespace {

// Whether GpuGeometry uploads a texture for this material (the same test).
bool hasUsableTexture(const Scene& scene, const Material& material) {
  if (material.texture < 0 || std::size_t(material.texture) >= scene.textures.size()) return false;
  const Texture& t = scene.textures[std::size_t(material.texture)];
  return t.width > 0 && t.height > 0 &&
         t.rgba.size() == std::size_t(t.width) * std::size_t(t.height) * 4;
}

}  // namespace

ReferenceValues referenceValues(const Scene& scene, const TriangleSoup& soup,
                                const std::vector<glm::vec3>& gridTriangles,
                                const ReferenceResult& reference, VoxelMode mode) {
  const std::size_t triangles = soup.size();
  if (gridTriangles.size() != 3 * triangles || soup.positions.size() != 3 * triangles ||
      soup.normals.size() != 3 * triangles) {
    throw std::invalid_argument("referenceValues: " + std::to_string(gridTriangles.size()) +
                                " grid-space vertices and " + std::to_string(soup.normals.size()) +
                                " normals, expected 3 per triangle of the soup (" +
                                std::to_string(triangles) + " triangles)");
  }
  ReferenceValues out;
  out.fragments.reserve(reference.fragments.size());
  out.textured.reserve(reference.fragments.size());
  for (const ReferenceFragment& f : reference.fragments) {
    const std::size_t t = f.triangle;
    if (t >= triangles) {
      throw std::invalid_argument("referenceValues: fragment of triangle " + std::to_string(t) +
                                  ", the soup has " + std::to_string(triangles));
    }
    // The material as GpuGeometry picks it: an index past the list takes the last material
    // (the default material when the scene has none).
    const Material material =
        scene.materials.empty()
            ? Material{}
            : scene.materials[std::min<std::size_t>(soup.materials[t], scene.materials.size() - 1)];
    out.textured.push_back(hasUsableTexture(scene, material) ? 1u : 0u);
    const glm::vec3* g = &gridTriangles[3 * t];
    const glm::vec3* n = &soup.normals[3 * t];
    const shared::TriBoxSetup s = shared::svoTriBoxSetup(g[0], g[1], g[2], 0.0f, 1.0f, 0u);
    const glm::vec3 voxel(shared::svoUnpackPosition(f.position));
    const glm::vec3 bc = shared::svoBarycentric(voxel + glm::vec3(0.5f), g[0], g[1], g[2]);
    const glm::vec3 normal = shared::svoFragmentNormal(bc, n[0], n[1], n[2], s.n);
    // Opacity as voxelize.frag gives it: the coverage in the conservative mode, 1 in the thin.
    const float coverage = mode == VoxelMode::Conservative
                               ? shared::svoVoxelCoverage(g[0], g[1], g[2], voxel)
                               : 1.0f;
    out.fragments.push_back(shared::VoxelFragment{
        f.position, shared::packUnorm4x8(glm::vec4(material.albedo, coverage)),
        shared::packSnorm4x8(glm::vec4(normal, 0.0f)), shared::svoPackRgb9e5(material.emission)});
  }
  return out;
}

}  // namespace svo
