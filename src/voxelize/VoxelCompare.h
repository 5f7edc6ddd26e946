// Compares the GPU fragment list with the CPU reference voxel for voxel, and classifies
// every difference: a boundary case is a voxel whose box touches a triangle only within
// `epsilon` of a voxel (it overlaps when grown by epsilon, not when shrunk by it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "shared/voxel_fragment.h"
#include "voxelize/ReferenceVoxelizer.h"

namespace svo {

struct VoxelComparison {
  std::size_t gpuFragments = 0;
  std::size_t cpuFragments = 0;
  std::size_t gpuVoxels = 0;
  std::size_t cpuVoxels = 0;
  std::size_t both = 0;
  std::size_t onlyGpu = 0;
  std::size_t onlyCpu = 0;
  std::size_t boundaryOnlyGpu = 0;         // of onlyGpu, the boundary cases
  std::size_t boundaryOnlyCpu = 0;         // of onlyCpu, the boundary cases
  std::size_t boundaryPairsCpu = 0;  // reference (triangle, voxel) pairs that are boundary cases
  std::vector<std::uint32_t> unexplained;  // differing voxels that are not boundary cases

  [[nodiscard]] bool exactUpToBoundary() const { return unexplained.empty(); }
  [[nodiscard]] std::string summary() const;
};

std::vector<std::uint32_t> distinctPositions(const std::vector<shared::VoxelFragment>& fragments);

VoxelComparison compareWithReference(const std::vector<shared::VoxelFragment>& gpu,
                                     const ReferenceResult& cpu,
                                     const std::vector<glm::vec3>& gridTriangles, VoxelMode mode,
                                     float epsilon = 1e-5f);

}  // namespace svo
