// The octree's build from a scene's geometry, in order: voxelization, the node pool
// (OctreeBuilder), neighbours, brick allocation, the leaf write, the border transfer and
// the mipmap. One object holds the compiled passes; each build returns new pools.
#pragma once

#include <vector>

#include "gl/ShaderLoader.h"
#include "octree/BorderTransfer.h"
#include "octree/BrickWriter.h"
#include "octree/Mipmapper.h"
#include "octree/OctreeBuilder.h"
#include "octree/OctreeNeighbours.h"
#include "report/MemoryReport.h"
#include "gl/Profiler.h"
#include "geometry/GpuGeometry.h"
#include "voxelize/VoxelizePass.h"

namespace svo {

// A built octree. The voxel fragment list it was built from is released when the build ends
// (no frame reads it: the leaf values are in the bricks); its count stays for the reports.
struct SparseVoxels {
  std::uint32_t fragmentCount = 0;
  Octree octree;
};

class OctreePipeline {
 public:
  explicit OctreePipeline(const gl::ShaderLibrary& shaders);

  SparseVoxels build(const GpuGeometry& geometry, const Grid& grid, VoxelMode mode,
                     Profiler& profiler, const OctreeBuildOptions& options = {});

  // Everything after the node pool: neighbours, bricks, the leaf write of all `lists`
  // (e.g. the static and the dynamic fragments), the border transfer and the mipmap. Keeps
  // the build-only buffers (a dynamic update needs them); build() frees them. `slots`: the
  // occupied voxels only, or 8 per brick for an octree that dynamic updates will change.
  void buildValues(Octree& octree, const std::vector<const FragmentList*>& lists,
                   Profiler& profiler, VoxelSlots slots, const OctreeBuildOptions& options = {});

  // Makes the albedo, normal and emission bricks of every level, which no frame reads (the
  // VDB export, the demo's voxel view and the tests do), from the leaf values the octree
  // keeps: the leaves' border transfer and the mipmap with those kinds. A no-op where they
  // exist; a change of the octree's contents (a dynamic update, a rebuild) drops them.
  void attributes(Octree& octree, Profiler& profiler);

 private:
  VoxelizePass voxelize_;
  OctreeBuilder builder_;
  OctreeNeighbours neighbours_;
  BrickAllocator bricks_;
  BrickWriter writer_;
  BorderTransfer border_;
  Mipmapper mipmapper_;
};

// Allocated and used bytes of every pool that stays after the build.
std::vector<PoolFigure> poolFigures(const SparseVoxels& voxels);

}  // namespace svo
