// Decoding a node pool (shaders/shared/octree.h) on the CPU, to compare the GPU build against
// ReferenceOctree: enumerate the nodes reachable from tile 0, count the tiles reached, and
// describe how two node lists differ. Robust against corrupt pools: never crashes, never loops.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "octree/ReferenceOctree.h"
#include "shared/octree.h"

namespace svo {

// What a traversal of a node pool found.
struct PoolCheck {
  std::size_t tilesInPool = 0;             // pool.size() / 8
  std::size_t tilesReached = 0;            // distinct tiles reached from tile 0 (tile 0 included)
  std::size_t nodesReached = 0;            // 8 * tilesReached
  std::vector<std::size_t> tilesPerLevel;  // element i: tiles reached holding level i + 1
  std::size_t problems = 0;                // how many problems were found in all
  std::string error;                       // the first problem, empty when none

  [[nodiscard]] bool ok() const { return error.empty(); }
  // tilesReached / tilesInPool (0 for an empty pool).
  [[nodiscard]] double utilization() const {
    return tilesInPool == 0 ? 0.0 : double(tilesReached) / double(tilesInPool);
  }
};

// The nodes of a depth-`depth` tree held in `pool`, reached from tile 0 (the level-1 nodes at
// positions (c & 1, c >> 1 & 1, c >> 2 & 1)) following the child tiles of subdivided nodes:
// child c of a node at position p is at 2p + offset(c) one level down. Sorted by
// (level, position); flags keep only SVO_NODE_SUBDIVIDE | SVO_NODE_LEAF.
//
// Problems (a pool shorter than one tile or not a whole number of tiles, a child tile out of
// range, a tile reached twice (a cycle or a shared tile), a subdivided node at level D or with
// child tile 0, a leaf flag above level D) are reported: the first in *error (node index,
// level, position, what was wrong), and the offending link is not followed. What was decoded
// is returned either way. `check`, when given, receives the counts.
std::vector<NodeRecord> enumerateNodePool(const std::vector<shared::OctreeNode>& pool, int depth,
                                          std::string* error = nullptr, PoolCheck* check = nullptr);

// A node of enumerateNodePoolIndexed: the record and where it sits in the pool.
struct IndexedNode {
  NodeRecord node;
  std::uint32_t index = 0;  // tile * 8 + child
  std::uint32_t brick = 0;  // the node's brick word as stored
};

// enumerateNodePool, keeping each node's index and brick word (to read its brick from the
// brick pool). Same order, same problems.
std::vector<IndexedNode> enumerateNodePoolIndexed(const std::vector<shared::OctreeNode>& pool,
                                                  int depth, std::string* error = nullptr,
                                                  PoolCheck* check = nullptr);

// The counts alone (for the pool utilization report).
PoolCheck checkNodePool(const std::vector<shared::OctreeNode>& pool, int depth);

// Empty when a and b hold the same nodes; else up to maxLines lines like
// "level 3 node (1,2,3): flags 0x80000000 vs missing", then "... N more differences" if any.
// Inputs need not be sorted.
std::string describeDifference(const std::vector<NodeRecord>& a, const std::vector<NodeRecord>& b,
                               std::size_t maxLines = 10);

// A node pool holding exactly `tree`: tile 0 = the root's children, then one tile per occupied
// node of levels 1..D-1 in (level, position) order; brick words 0. A GPU build allocates the
// tiles in another order, so compare pools through enumerateNodePool, not word by word.
std::vector<shared::OctreeNode> makeNodePool(const ReferenceOctree& tree);

}  // namespace svo
