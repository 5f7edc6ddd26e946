// Builds the octree's node pool top-down from a voxel fragment list (Crassin & Green 2012):
// a counting step sizes the pool exactly, then for each level a flag step marks the nodes
// that hold fragments, an allocate step gives each marked node a child tile, and an
// initialise step clears the new tiles. Thread counts of the allocate and initialise steps
// come from counters on the GPU (indirect dispatch); the level loop reads nothing back.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "octree/Octree.h"
#include "gl/Profiler.h"
#include "voxelize/VoxelizePass.h"

namespace svo {

// Thrown when the pools cannot be allocated: what() names the bytes needed and the deepest
// level that would fit.
class OctreeAllocationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct OctreeBuildOptions {
  // Bytes the node pool may take; 0 means the driver's shader storage limit.
  std::uint64_t nodePoolLimitBytes = 0;
  // Bytes the brick pool may take (BrickAllocator::kBytesPerBrick a brick); 0: no limit
  // beyond the driver's 3D texture size.
  std::uint64_t brickPoolLimitBytes = 0;
  // > 0: a node pool of at most this many tiles instead of the counted size, so that tests
  // can force the GPU's overflow path (the build then throws OctreeAllocationError).
  std::uint32_t tileCapacityForTest = 0;
};

class OctreeBuilder {
 public:
  explicit OctreeBuilder(const gl::ShaderLibrary& shaders);

  Octree build(const FragmentList& fragments, Profiler& profiler,
               const OctreeBuildOptions& options = {});

 private:
  friend class DynamicOctree;
  // Occupied cells per level (index 1..D-1) of a fragment list. With `keepBits`, the bit
  // grid is kept between calls (and cleared again by the same fragments before returning).
  std::vector<std::uint32_t> countCells(const FragmentList& list, gl::Buffer* keepBits);
  static void bindLevelBuffers(const FragmentList& list, const Octree::Contents& octree,
                               const gl::Buffer& state, const gl::Buffer& flagged,
                               const gl::Buffer& touched);
  // The flag, allocate and initialise steps of levels 1..D, with the buffers bound.
  void runLevels(const FragmentList& list, int depth, std::uint32_t staticNodes,
                 Profiler& profiler);

  gl::Program count_;
  gl::Program flag_;
  gl::Program allocate_;
  gl::Program init_;
  gl::Program prepare_;
};

}  // namespace svo
