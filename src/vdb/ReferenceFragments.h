// Voxel fragments from the CPU reference voxelizer, with attributes from each fragment's
// triangle: the material's albedo (opacity 1) and emission, and the face normal. What the
// dense reference export builds its octree from (textures are not sampled).
#pragma once

#include <vector>

#include "scene/Scene.h"
#include "scene/TriangleSoup.h"
#include "shared/voxel_fragment.h"
#include "voxelize/ReferenceVoxelizer.h"

namespace svo {

std::vector<shared::VoxelFragment> referenceVoxelFragments(const Scene& scene,
                                                           const TriangleSoup& soup,
                                                           const ReferenceResult& reference);

}  // namespace svo
