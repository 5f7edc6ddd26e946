// The sparse voxel octree on the GPU: the node pool (tiles of 2x2x2 nodes, see
// shaders/shared/octree.h) and the counts that sized it.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "gl/Dispatch.h"
#include "gl/Handles.h"
#include "octree/BrickPool.h"
#include "shared/bindings.h"
#include "shared/octree.h"
#include "voxelize/Grid.h"

namespace svo {

// Every pass that changes an octree does it through `edit` (or hands the builder's contents to
// the constructor), and every change is checked against the invariants of
// src/octree/OctreeInvariants.h when it ends: nothing else can write the pools or the counts.
class Octree {
 public:
  // The tiles of each level as ranges: the static build's, then a dynamic update's.
  struct TileRange {
    std::uint32_t start = 0;
    std::uint32_t count = 0;
  };
  // What an octree holds. Passes write it inside `edit` only.
  struct Contents {
    Grid grid;
    gl::Buffer nodePool;             // OctreeNode[8 * tileCapacity]
    BrickPool bricks;                // one 3x3x3 brick per non-empty node (BrickAllocator)
    gl::Buffer nodePositions;        // build only: packed position of each non-empty node
    gl::Buffer leafAccumulators;     // the leaf write's sums, SVO_ACCUMULATOR_WORDS per voxel (8 per brick)
    gl::Buffer neighbourPool;        // uint[6 * nodes]: X+, X-, Y+, Y-, Z+, Z- (OctreeNeighbours)
    std::uint32_t tileCapacity = 0;  // tiles the pool holds
    std::uint32_t tilesUsed = 0;     // tiles the build allocated (read after the build)
    std::vector<std::uint32_t> occupied;    // occupied cells per level 0..L, [0] = root, [L] = leaves
    std::uint32_t voxels = 0;               // occupied voxels (the leaves' 2x2x2 each hold 1..8)
    std::vector<std::uint32_t> levelTiles;  // tiles per level, [1] = the root's children
    std::vector<std::uint32_t> levelStart;  // first tile of each level (tiles are level-ordered)
    std::vector<std::vector<TileRange>> levelRanges;
    // Bricks the brick pool must hold, when more than the occupied counts say (dynamic content).
    std::uint64_t brickBound = 0;
  };

  Octree() = default;  // empty: no pool, depth 0; only a build makes a usable one
  // Takes a build's contents and checks them, naming `pass` when an invariant does not hold.
  Octree(Contents contents, const char* pass) : c_(std::move(contents)) { check(pass); }

  // Runs `change` on the contents, then checks the invariants and throws std::logic_error
  // naming `pass` and the first that does not hold. An edit inside another edit (a pass that
  // calls another) is checked once, when the outermost ends. When `change` throws, the
  // exception goes on unchecked.
  template <class Change>
  void edit(const char* pass, Change&& change) {
    {
      const EditDepth guard(editDepth_);
      std::forward<Change>(change)(c_);
    }
    if (editDepth_ == 0) check(pass);
  }

  [[nodiscard]] const Contents& contents() const { return c_; }
  [[nodiscard]] const Grid& grid() const { return c_.grid; }
  [[nodiscard]] const gl::Buffer& nodePool() const { return c_.nodePool; }
  [[nodiscard]] const BrickPool& bricks() const { return c_.bricks; }
  [[nodiscard]] const gl::Buffer& nodePositions() const { return c_.nodePositions; }
  [[nodiscard]] const gl::Buffer& leafAccumulators() const { return c_.leafAccumulators; }
  [[nodiscard]] const gl::Buffer& neighbourPool() const { return c_.neighbourPool; }
  [[nodiscard]] std::uint32_t tileCapacity() const { return c_.tileCapacity; }
  [[nodiscard]] std::uint32_t tilesUsed() const { return c_.tilesUsed; }
  [[nodiscard]] const std::vector<std::uint32_t>& occupied() const { return c_.occupied; }
  [[nodiscard]] std::uint32_t voxelCount() const { return c_.voxels; }
  [[nodiscard]] const std::vector<std::uint32_t>& levelTiles() const { return c_.levelTiles; }
  [[nodiscard]] const std::vector<std::uint32_t>& levelStart() const { return c_.levelStart; }
  [[nodiscard]] const std::vector<std::vector<TileRange>>& levelRanges() const {
    return c_.levelRanges;
  }
  [[nodiscard]] std::uint64_t brickBound() const { return c_.brickBound; }

  // The leaf level L: a leaf holds 2x2x2 voxels (Crassin et al. 2011), so a grid of 2^D voxels
  // per axis has L = D - 1 levels below the root (shared/octree.h).
  [[nodiscard]] int depth() const { return c_.grid.depth - int(SVO_LEAF_VOXEL_SHIFT); }
  // The voxels' depth D: 2^D voxels per axis (the grid's).
  [[nodiscard]] int voxelDepth() const { return c_.grid.depth; }
  [[nodiscard]] std::size_t nodePoolBytes() const {
    return std::size_t(c_.tileCapacity) * 8 * sizeof(shared::OctreeNode);
  }
  [[nodiscard]] std::size_t nodePoolUsedBytes() const {
    return std::size_t(c_.tilesUsed) * 8 * sizeof(shared::OctreeNode);
  }
  [[nodiscard]] double nodePoolUtilization() const {
    return c_.tileCapacity == 0 ? 0.0 : double(c_.tilesUsed) / double(c_.tileCapacity);
  }
  [[nodiscard]] std::size_t nodeCount() const { return std::size_t(c_.tileCapacity) * 8; }
  [[nodiscard]] std::size_t neighbourPoolBytes() const { return c_.neighbourPool.size(); }
  [[nodiscard]] std::vector<shared::OctreeNode> downloadNodes() const {
    return c_.nodePool.read<shared::OctreeNode>(std::size_t(c_.tileCapacity) * 8);
  }

 private:
  struct EditDepth {
    explicit EditDepth(int& d) : depth(d) { ++depth; }
    ~EditDepth() { --depth; }
    EditDepth(const EditDepth&) = delete;
    EditDepth& operator=(const EditDepth&) = delete;
    int& depth;
  };
  void check(const char* pass) const;  // checkOctree (OctreeInvariants.cpp)

  Contents c_;
  int editDepth_ = 0;
};

// Runs the bound program once per tile range of `level`, one thread per node, with the
// uniforms levelStart (first tile) and levelNodes set for each range.
inline void dispatchLevelNodes(const Octree& octree, int level, const gl::Program& program) {
  for (const Octree::TileRange& r : octree.levelRanges()[std::size_t(level)]) {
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
