// What an octree of a scene will cost before it is built: the CPU reference voxelizer counts
// the fragments and the occupied cells of every level (the GPU voxelizer agrees with it
// fragment for fragment, docs/reference-voxelizer.md), and the same sizing rules the GPU
// passes use turn the counts into the bytes of every pool. `svo memory` checks that the
// figures equal what the build allocates; render, demo and study use them to refuse a depth
// that does not fit the budget, or to pick the deepest one that does (`-d auto`), before any
// GPU work (docs/memory.md, "Planning a depth").
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "report/MemoryReport.h"

namespace svo {

struct Scene;
struct TriangleSoup;

// The counts that size the pools of an octree of `depth`.
struct SceneCounts {
  int depth = 0;
  std::uint64_t fragments = 0;          // (triangle, voxel) overlaps, conservative mode
  std::vector<std::uint64_t> occupied;  // occupied cells per level, [0] = 1 (the root) .. [depth] (voxels)
};

// Counts `gridTriangles` (three grid-space vertices per triangle, toGridSpace) at `depth`.
SceneCounts countScene(const std::vector<glm::vec3>& gridTriangles, int depth);

// Everything an octree-store frame keeps (the first `frame` pools) and what only the build
// holds for a while, with the peak of the build's phases.
struct OctreePlan {
  int depth = 0;
  std::vector<PoolFigure> frame;      // resident while frames are drawn
  std::vector<PoolFigure> buildOnly;  // released by the end of the build
  std::uint64_t peakBytes = 0;        // the most allocated at once, build or frame
  glm::uvec3 brickGrid{0};

  [[nodiscard]] std::uint64_t frameBytes() const;
  std::uint64_t bricks = 0;  // bricks handed out (non-empty nodes of levels 1..depth - 1)
  // The largest pool of the frame.
  [[nodiscard]] const PoolFigure& largestPool() const;
};

class OctreePlanError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The pools' sizes for `counts`, with the brick grid chosen as BrickAllocator chooses it
// (sides at most `maxBricksPerAxis`). Throws OctreePlanError when a pool passes a hard limit
// of the driver: a brick grid past the 3D texture size, a buffer past `maxBufferBytes`.
OctreePlan planOctree(const SceneCounts& counts, std::uint32_t maxBricksPerAxis,
                      std::uint64_t maxBufferBytes);


// "the octree at 512^3 needs a peak of N MiB (the largest pool: radiance (6 directions), M MiB) but
// the budget is B MiB".
std::string overBudget(const OctreePlan& plan, std::uint64_t budgetBytes);

// Mebibytes with three decimals, for messages.
std::string mebibytes(std::uint64_t bytes);

}  // namespace svo
