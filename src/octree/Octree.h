// The sparse voxel octree on the GPU: the node pool (tiles of 2x2x2 nodes, see
// shaders/shared/octree.h) and the counts that sized it.
#pragma once

#include <cstdint>
#include <vector>

#include "gl/Dispatch.h"
#include "gl/Handles.h"
#include "octree/BrickPool.h"
#include "shared/bindings.h"
#include "shared/octree.h"
#include "voxelize/Grid.h"

namespace svo {

struct Octree {
  Grid grid;
  gl::Buffer nodePool;             // OctreeNode[8 * tileCapacity]
  BrickPool bricks;                // one 3x3x3 brick per non-empty node (BrickAllocator)
  gl::Buffer nodePositions;        // build only: packed position of each non-empty node
  gl::Buffer leafAccumulators;     // the leaf write's sums, SVO_ACCUMULATOR_WORDS per brick
  gl::Buffer neighbourPool;        // uint[6 * nodes]: X+, X-, Y+, Y-, Z+, Z- (OctreeNeighbours)
  std::uint32_t tileCapacity = 0;  // tiles the pool holds
  std::uint32_t tilesUsed = 0;     // tiles the build allocated (read after the build)
  std::vector<std::uint32_t> occupied;    // occupied cells per level, [0] = root
  std::vector<std::uint32_t> levelTiles;  // tiles per level, [1] = the root's children
  std::vector<std::uint32_t> levelStart;  // first tile of each level (tiles are level-ordered)
  // The tiles of each level as ranges: the static build's, then a dynamic update's.
  struct TileRange {
    std::uint32_t start = 0;
    std::uint32_t count = 0;
  };
  std::vector<std::vector<TileRange>> levelRanges;
  // Bricks the brick pool must hold, when more than the occupied counts say (dynamic content).
  std::uint64_t brickBound = 0;

  [[nodiscard]] int depth() const { return grid.depth; }
  [[nodiscard]] std::size_t nodePoolBytes() const {
    return std::size_t(tileCapacity) * 8 * sizeof(shared::OctreeNode);
  }
  [[nodiscard]] std::size_t nodePoolUsedBytes() const {
    return std::size_t(tilesUsed) * 8 * sizeof(shared::OctreeNode);
  }
  [[nodiscard]] double nodePoolUtilization() const {
    return tileCapacity == 0 ? 0.0 : double(tilesUsed) / double(tileCapacity);
  }
  [[nodiscard]] std::size_t nodeCount() const { return std::size_t(tileCapacity) * 8; }
  [[nodiscard]] std::size_t neighbourPoolBytes() const { return neighbourPool.size(); }
  [[nodiscard]] std::vector<shared::OctreeNode> downloadNodes() const {
    return nodePool.read<shared::OctreeNode>(std::size_t(tileCapacity) * 8);
  }
};

// Runs the bound program once per tile range of `level`, one thread per node, with the
// uniforms levelStart (first tile) and levelNodes set for each range.
inline void dispatchLevelNodes(const Octree& octree, int level, const gl::Program& program) {
  for (const Octree::TileRange& r : octree.levelRanges[std::size_t(level)]) {
    glUniform1ui(program.uniform("levelStart"), r.start);
    glUniform1ui(program.uniform("levelNodes"), r.count * 8u);
    gl::dispatchThreads(std::uint64_t(r.count) * 8);
  }
}

// Dispatches the bound program with the indirect arguments at the start of `args` (a work
// list's header, shaders/shared/work_list.h, or a build state).
inline void dispatchIndirect(const gl::Buffer& args) {
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, args.id());
  glDispatchComputeIndirect(0);
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
}

// Runs the bound program (compiled with SVO_NODE_LIST, lib/work_nodes.glsl) once per node of
// the work list `list`: binds it at SVO_BIND_WORK_LIST and dispatches with the arguments it holds.
inline void dispatchWorkList(const gl::Buffer& list) {
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_WORK_LIST, list.id());
  dispatchIndirect(list);
}

}  // namespace svo
