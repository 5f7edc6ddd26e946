// Helpers for the GPU octree tests: build a scene's octree on the GPU, and find where each
// node of a downloaded pool sits.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "octree/Octree.h"
#include "octree/OctreeBuilder.h"
#include "octree/OctreePipeline.h"
#include "octree/ReferenceBricks.h"
#include "scene/Scene.h"
#include "scene/TriangleSoup.h"
#include "voxelize/VoxelizePass.h"

namespace svo::test {

struct Built {
  FragmentList list;
  std::vector<shared::VoxelFragment> fragments;
  Octree octree;
};

// Voxelizes (conservative) and builds the node pool.
Built buildOnGpu(const Scene& scene, int depth, const OctreeBuildOptions& options = {});

// Then neighbours, bricks, the leaf write and the border transfer.
// Neighbours, bricks, leaf write, border transfer and mipmap, then the attribute bricks.
void buildBricksOnGpu(Built& built);
// The albedo, normal and emission bricks (OctreePipeline::attributes) where they are missing.
void makeBrickAttributes(Octree& octree);

// One OctreePipeline for the tests (built on first use, in the test GL context).
OctreePipeline& pipeline();
// The static build of `scene` on `grid` as the renderer makes it (OctreePipeline::build:
// conservative voxelization, no attribute bricks), with them made when `attributes`.
SparseVoxels buildPipeline(const Scene& scene, const TriangleSoup& soup, const Grid& grid,
                           bool attributes = false);

// Level and position of every node reached from the root tile, by node index (level -1 for
// nodes not reached).
struct Location {
  int level = -1;
  glm::ivec3 position{0};
};
std::vector<Location> locateNodes(const std::vector<shared::OctreeNode>& pool);

// Every brick sample of every node against the CPU reference, all four attributes.
struct BrickComparison {
  double maxErr[4] = {0, 0, 0, 0};  // albedo, normal, emission (relative), opacity
  std::size_t compared = 0;         // samples
  std::size_t missing = 0;          // GPU nodes with a brick the reference lacks
  std::size_t differing = 0;        // values off by more than half a unit
  std::size_t anisotropic = 0;      // interior samples whose x and y opacity differ
};
// Makes the attribute bricks first where they are missing.
BrickComparison compareBricks(Octree& octree, const ReferenceBricks& cpu);

}  // namespace svo::test
