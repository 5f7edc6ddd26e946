#include "vdb/ReferenceFragments.h"

#include <cmath>

namespace svo {

std::vector<shared::VoxelFragment> referenceVoxelFragments(const Scene& scene,
                                                           const TriangleSoup& soup,
                                                           const ReferenceResult& reference) {
  std::vector<shared::VoxelFragment> out;
  out.reserve(reference.fragments.size());
  for (const ReferenceFragment& f : reference.fragments) {
    const std::size_t t = f.triangle;
    const std::uint32_t m = soup.materials[t];
    const Material material = m < scene.materials.size() ? scene.materials[m] : Material{};
    const glm::vec3& a = soup.positions[3 * t];
    const glm::vec3 n = glm::cross(soup.positions[3 * t + 1] - a, soup.positions[3 * t + 2] - a);
    const float len = glm::length(n);
    const glm::vec3 normal = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
    out.push_back(shared::VoxelFragment{
        f.position, shared::packUnorm4x8(glm::vec4(material.albedo, 1.0f)),
        shared::packSnorm4x8(glm::vec4(normal, 0.0f)), shared::svoPackRgb9e5(material.emission)});
  }
  return out;
}

ReferenceOctree referenceOctree(const Scene& scene, const TriangleSoup& soup, const Grid& grid,
                                std::size_t* fragments) {
  const ReferenceResult ref =
      voxelizeReference(toGridSpace(soup.positions, grid), grid.resolution(), {});
  if (fragments != nullptr) *fragments = ref.fragments.size();
  return ReferenceOctree(referenceVoxelFragments(scene, soup, ref), grid.depth);
}

}  // namespace svo
