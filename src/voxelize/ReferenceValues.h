// The values the GPU voxelization pass gives each (triangle, voxel) fragment, computed on the
// CPU for the reference fragments with the same shared code (shaders/shared/
// voxel_attributes.h): material albedo with the voxel's coverage as opacity (svoVoxelCoverage,
// 1 in the thin mode), the interpolated shading normal at the
// voxel centre's projection, material emission. With them the GPU fragment list can be
// checked value for value, not only voxel for voxel.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scene/Scene.h"
#include "scene/TriangleSoup.h"
#include "shared/voxel_fragment.h"
#include "voxelize/ReferenceVoxelizer.h"

namespace svo {

struct ReferenceValues {
  std::vector<shared::VoxelFragment> fragments;  // one per reference fragment, same order
  // 1 where the fragment's material has a texture: the GPU multiplies the albedo by a texture
  // sample, which the reference does not take, so that fragment's albedo is not comparable.
  std::vector<std::uint8_t> textured;
};

// `gridTriangles` is toGridSpace(soup.positions, grid), what `reference` was computed from.
// Throws std::invalid_argument when the sizes do not match or a fragment names a triangle
// that is not there.
ReferenceValues referenceValues(const Scene& scene, const TriangleSoup& soup,
                                const std::vector<glm::vec3>& gridTriangles,
                                const ReferenceResult& reference,
                                VoxelMode mode = VoxelMode::Conservative);

}  // namespace svo
