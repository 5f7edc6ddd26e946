// Bindings shared by the octree build passes.
#include "shared/bindings.h"
#include "shared/octree.h"
#include "shared/octree_build.h"
#include "shared/voxel_fragment.h"

layout(std430, binding = SVO_BIND_FRAGMENTS) readonly restrict buffer FragmentBuffer {
  VoxelFragment fragments[];
};
layout(std430, binding = SVO_BIND_NODE_POOL) restrict buffer NodePool { OctreeNode nodes[]; };
layout(std430, binding = SVO_BIND_BUILD_STATE) restrict buffer BuildState {
  OctreeBuildState state;
};
// Build-only: each non-empty node's position at its level (packed like voxel positions).
layout(std430, binding = SVO_BIND_NODE_POSITIONS) writeonly restrict buffer NodePositions {
  uint positions[];
};

// Nodes the flag step newly marked for subdivision: the allocate step's work list.
layout(std430, binding = SVO_BIND_FLAGGED_NODES) restrict buffer FlaggedNodes { uint flagged[]; };
// Dynamic updates: nodes below the static watermark they changed, restored next frame.
layout(std430, binding = SVO_BIND_TOUCHED_NODES) writeonly restrict buffer TouchedNodes {
  uint touched[];
};

uniform uint fragmentCount;
uniform uint staticNodeCount;  // nodes below the static watermark (0 for the static build)
uniform uint depth;  // L: leaves are at level L (voxel positions >> SVO_LEAF_VOXEL_SHIFT)
uniform uint level;  // the level this pass works on

// The node at `targetLevel` (>= 1) that holds leaf position p, following child pointers from
// the root tile. Returns 0xFFFFFFFF if a pointer on the way is missing or out of the pool.
uint descend(uvec3 p, uint targetLevel) {
  uint node = svoChildIndex(p, depth, 0u);
  for (uint l = 1u; l < targetLevel; ++l) {
    uint tile = nodes[node].child & SVO_NODE_CHILD_MASK;
    if (tile == 0u || tile >= state.tileCapacity) return 0xFFFFFFFFu;
    node = tile * 8u + svoChildIndex(p, depth, l);
  }
  return node;
}
