// A picture of the voxels of a fragment list: each voxel's averaged albedo and emission,
// ray cast on the CPU (Amanatides & Woo grid traversal) from the scene camera.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/Scene.h"
#include "shared/voxel_fragment.h"
#include "voxelize/Grid.h"

namespace svo {

struct VoxelImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // sRGB, rows top to bottom
  std::size_t voxelsHit = 0;      // pixels whose ray hit a voxel
};

VoxelImage renderVoxels(const std::vector<shared::VoxelFragment>& fragments, const Grid& grid,
                        const Camera& camera, int width, int height);

}  // namespace svo
