#include "octree/OctreePlan.h"

#include <algorithm>
#include <cstdio>

#include "octree/BrickPool.h"
#include "shared/brick.h"
#include "shared/octree.h"
#include "shared/radiance.h"
#include "shared/voxel_fragment.h"
#include "voxelize/ReferenceVoxelizer.h"

namespace svo {

SceneCounts countScene(const std::vector<glm::vec3>& gridTriangles, int depth) {
  const ReferenceResult ref = voxelizeReference(gridTriangles, 1 << depth);
  SceneCounts c;
  c.depth = depth;
  c.fragments = ref.fragments.size();
  c.occupied.assign(std::size_t(depth) + 1, 0);
  c.occupied[0] = 1;
  c.occupied[std::size_t(depth)] = ref.voxels.size();
  // Coarser levels: the distinct parents, level by level (a cell of level l is occupied when
  // one of its children is; the GPU count step sets the same bits from the fragments).
  std::vector<std::uint32_t> cells(ref.voxels.begin(), ref.voxels.end());
  for (int l = depth - 1; l >= 1; --l) {
    for (std::uint32_t& p : cells) {
      const glm::uvec3 v = shared::svoUnpackPosition(p) >> 1u;
      p = shared::svoPackPosition(v);
    }
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    c.occupied[std::size_t(l)] = cells.size();
  }
  return c;
}

std::uint64_t OctreePlan::frameBytes() const { return totalAllocated(frame); }

const PoolFigure& OctreePlan::largestPool() const {
  return *std::max_element(frame.begin(), frame.end(), [](const PoolFigure& a, const PoolFigure& b) {
    return a.allocatedBytes < b.allocatedBytes;
  });
}

OctreePlan planOctree(const SceneCounts& counts, std::uint32_t maxBricksPerAxis,
                      std::uint64_t maxBufferBytes) {
  const int D = counts.depth;
  const int L = D - int(SVO_LEAF_VOXEL_SHIFT);  // the leaf level: a leaf holds 2x2x2 voxels
  const auto occ = [&](int l) { return counts.occupied[std::size_t(l)]; };
  OctreePlan plan;
  plan.depth = D;

  // As VoxelizePass: the counting pass sizes the list exactly.
  const std::uint64_t fragmentBytes = counts.fragments * sizeof(shared::VoxelFragment);
  // As OctreeBuilder: tile 0 for the root's children, one tile per occupied cell of levels
  // 1..L-1; the node positions and the neighbour pool are parallel to the nodes.
  std::uint64_t tiles = 1;
  std::uint64_t widest = 1;
  for (int l = 1; l < L; ++l) {
    tiles += occ(l);
    widest = std::max(widest, occ(l));
  }
  const std::uint64_t nodes = tiles * 8;
  const std::uint64_t nodeBytes = nodes * sizeof(shared::OctreeNode);
  // As BrickAllocator: one brick per non-empty node of levels 1..L, the subdivided nodes'
  // (levels 1..L-1) first.
  std::uint64_t bricks = 0, interiorBricks = 0;
  for (int l = 1; l <= L; ++l) bricks += occ(l);
  for (int l = 1; l < L; ++l) interiorBricks += occ(l);
  // The leaf write's accumulators are per voxel, 8 per brick; the leaf values and the
  // injection sums per occupied voxel (a static build's voxel map).
  const std::uint64_t perVoxel = SVO_VOXELS_PER_LEAF;
  const std::uint64_t voxels = occ(D);

  if (fragmentBytes > maxBufferBytes) {
    throw OctreePlanError("the fragment list needs " + std::to_string(fragmentBytes) +
                          " bytes but a shader storage buffer holds at most " +
                          std::to_string(maxBufferBytes));
  }
  if (nodeBytes > maxBufferBytes || tiles > SVO_NODE_CHILD_MASK) {
    throw OctreePlanError("the node pool needs " + std::to_string(nodeBytes) + " bytes (" +
                          std::to_string(tiles) +
                          " tiles) but a shader storage buffer holds at most " +
                          std::to_string(maxBufferBytes));
  }
  const glm::uvec3 grid =
      bricks > 0xFFFFFFFFull ? glm::uvec3(0) : brickGridFor(std::uint32_t(bricks), maxBricksPerAxis);
  if (grid.x == 0) {
    throw OctreePlanError("the brick pool needs " + std::to_string(bricks) +
                          " bricks but a 3D texture holds at most " +
                          std::to_string(maxBricksPerAxis) + "^3");
  }
  plan.brickGrid = grid;
  plan.bricks = bricks;
  const std::uint64_t capacity = std::uint64_t(grid.x) * grid.y * grid.z;
  const std::uint64_t texels = capacity * 27;
  const std::uint64_t usedTexels = bricks * 27;
  // As RadianceBuilder::prepare: the six directions over the subdivided nodes' layers, the
  // leaves' colour over theirs (a static build: no mixed layers).
  const RadianceLayers layers = radianceLayers(grid, std::uint32_t(interiorBricks), 0xFFFFFFFFu);
  const std::uint64_t layerTexels = std::uint64_t(grid.x) * grid.y * 27;
  const std::uint64_t directionTexels = layerTexels * layers.directions;
  const std::uint64_t leafTexels = layerTexels * (grid.z - layers.leafLayer0);

  // Named as poolFigures() (src/octree/OctreePipeline.cpp) and radiancePoolFigures()
  // (src/gi/RadiancePool.cpp) name the measured pools.
  plan.frame = {
      {"node pool", nodeBytes, nodeBytes},
      {"node positions", nodes * 4, nodes * 4},
      {"brick opacity", texels * 4, usedTexels * 4},
      {"voxel map", capacity * SVO_VOXEL_MAP_WORDS * 4, bricks * SVO_VOXEL_MAP_WORDS * 4},
      {"leaf values", std::max<std::uint64_t>(voxels, 1) * SVO_LEAF_VALUE_WORDS * 4,
       voxels * SVO_LEAF_VALUE_WORDS * 4},
      {"radiance (6 directions)", directionTexels * 6 * 4, interiorBricks * 27 * 6 * 4},
      {"radiance leaf colour", leafTexels * 4, (bricks - interiorBricks) * 27 * 4},
      {"radiance injection", std::max<std::uint64_t>(voxels, 1) * SVO_INJECTION_WORDS * 4,
       voxels * SVO_INJECTION_WORDS * 4},
  };
  std::uint64_t countBits = 0;
  for (int l = 1; l < D; ++l) countBits += std::uint64_t(1) << (3 * l);
  const std::uint64_t countBytes = (countBits + 31) / 32 * 4;
  const std::uint64_t accumulatorBytes = capacity * perVoxel * SVO_ACCUMULATOR_WORDS * 4;
  plan.buildOnly = {
      {"fragment list", fragmentBytes, fragmentBytes},
      {"count step bits", countBytes, countBytes},
      {"neighbour pool", nodes * 6 * 4, nodes * 6 * 4},
      {"flagged nodes", widest * 4, widest * 4},
      {"leaf accumulators", accumulatorBytes, bricks * perVoxel * SVO_ACCUMULATOR_WORDS * 4},
  };
  // The build's phases, in order; each holds what is allocated at once.
  // The opacity bricks, the voxel map and the leaf values (the attribute bricks are made only
  // on demand).
  const std::uint64_t brickBytes = texels * 4 + capacity * SVO_VOXEL_MAP_WORDS * 4 +
                                   std::max<std::uint64_t>(voxels, 1) * SVO_LEAF_VALUE_WORDS * 4;
  const std::uint64_t phases[] = {
      fragmentBytes + countBytes,                                        // count step
      fragmentBytes + nodeBytes + nodes * 4 + widest * 4,                // node levels
      fragmentBytes + nodeBytes + nodes * 4 + nodes * 24 + brickBytes +  // leaf values
          accumulatorBytes,
      plan.frameBytes(),  // frames: the accumulators gone, the radiance made
  };
  plan.peakBytes = *std::max_element(std::begin(phases), std::end(phases));
  return plan;
}

std::string overBudget(const OctreePlan& plan, std::uint64_t budgetBytes) {
  const PoolFigure& largest = plan.largestPool();
  return "the octree at " + std::to_string(1u << plan.depth) + "^3 needs a peak of " +
         mebibytes(plan.peakBytes) + " (" + mebibytes(plan.frameBytes()) +
         " for a frame; the largest pool: " + largest.name + ", " +
         mebibytes(largest.allocatedBytes) + ") but the budget is " + mebibytes(budgetBytes);
}

std::string mebibytes(std::uint64_t bytes) {
  char text[48];
  std::snprintf(text, sizeof text, "%.3f MiB", double(bytes) / 1048576.0);
  return text;
}

}  // namespace svo
