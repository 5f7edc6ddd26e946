// The CPU reference voxelizer: Schwarz & Seidel 2010 triangle/box overlap (the same test
// the GPU pass runs, from shaders/shared/tri_box_overlap.h), applied to every triangle,
// split over all cores. It is what the GPU voxelization is compared against.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace svo {

enum class VoxelMode : std::uint32_t { Conservative = 0, Thin = 1 };

struct ReferenceOptions {
  VoxelMode mode = VoxelMode::Conservative;
  int threads = 0;          // 0: all hardware threads
  bool exhaustive = false;  // test every voxel of each triangle's bounding box instead of
                            // the columns along its dominant axis (slow; cross-checks the scan)
};

// One (triangle, voxel) overlap.
struct ReferenceFragment {
  std::uint32_t position;  // packed like VoxelFragment::position: x | y << 10 | z << 20
  std::uint32_t triangle;  // index into the input triangles
};

struct ReferenceResult {
  std::vector<ReferenceFragment> fragments;  // sorted by (position, triangle)
  std::vector<std::uint32_t> voxels;         // distinct packed positions, sorted
};

// `gridTriangles`: three grid-space vertices per triangle (Grid::toGrid of world space).
// Voxels outside [0, resolution) are dropped.
ReferenceResult voxelizeReference(const std::vector<glm::vec3>& gridTriangles, int resolution,
                                  const ReferenceOptions& options = {});

// Whether one triangle overlaps voxel `voxel` when the voxel's box is grown by `epsilon`
// (in voxels) on every side; a negative epsilon shrinks it. Used to classify differences
// between the GPU and the reference as boundary cases.
bool triangleTouchesVoxel(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                          const glm::ivec3& voxel, VoxelMode mode, float epsilon);

}  // namespace svo
