// The independent check of the leaves against OpenVDB's own voxelization (issue 4): with d the
// distance in voxels from a leaf voxel's centre to the nearest triangle
// (tools::meshToUnsignedDistanceField on a grid aligned to ours, index centres at voxel
// centres), every voxel with d <= 0.5 must be a leaf, and no leaf may have d > sqrt(3)/2.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "octree/ReferenceOctree.h"
#include "voxelize/Grid.h"

namespace svo {

struct BoundCheck {
  double tolerance = 0.0;        // in voxels, subtracted from 0.5 and added to sqrt(3)/2
  std::size_t leaves = 0;        // leaves checked
  std::size_t inner = 0;         // voxels in the grid with d <= 0.5 - tolerance
  std::size_t missingInner = 0;  // of those, not leaves (the first bound violated)
  std::size_t farLeaves = 0;     // leaves with d > sqrt(3)/2 + tolerance (the second)
  double maxLeafDistance = 0.0;  // largest d of a leaf, in voxels
  [[nodiscard]] bool ok() const { return missingInner == 0 && farLeaves == 0; }
};

// `worldTriangles`: three world-space vertices per triangle; `leaves`: the packed positions of
// the leaf voxels in `grid` (any order, e.g. gpuLeafPositions of a GPU octree). Throws
// std::invalid_argument for a leaf outside the grid.
BoundCheck checkLeafBounds(const std::vector<glm::vec3>& worldTriangles, const Grid& grid,
                           std::vector<std::uint32_t> leaves, double tolerance = 1e-3);

// The leaves of `octree` (of the same depth as `grid`).
BoundCheck checkLeafBounds(const std::vector<glm::vec3>& worldTriangles, const Grid& grid,
                           const ReferenceOctree& octree, double tolerance = 1e-3);

}  // namespace svo
