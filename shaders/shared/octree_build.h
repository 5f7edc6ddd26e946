// State of the top-down octree build, kept on the GPU between passes so that the level loop
// needs no CPU readback: the tile counter, where each level's tiles start and end, and the
// indirect dispatch arguments that the prepare pass writes for the next pass.
#ifndef SVO_OCTREE_BUILD_H
#define SVO_OCTREE_BUILD_H
#include "shared/common.h"

#define SVO_OCTREE_MAX_LEVELS 16

// The modes of shaders/octree_prepare.comp (uniform `mode`):
#define SVO_PREPARE_BEFORE_ALLOCATE 0u  // open the next level's tiles, a thread per flagged node
#define SVO_PREPARE_AFTER_ALLOCATE 1u   // close them, a thread per node of the new tiles

SVO_NAMESPACE_BEGIN

struct OctreeBuildState {
  uvec4 dispatchArgs;  // xyz: indirect compute dispatch (num_groups), w unused
  uint tileCounter;    // tiles allocated so far (tile 0, the root's children, included)
  uint tileCapacity;   // tiles the node pool holds
  uint overflow;       // set to 1 when an allocation found the pool full
  uint leafCount;      // distinct leaves newly flagged at level D
  uint flaggedCount;     // nodes of the current level newly flagged for subdivision
  uint flaggedCapacity;  // entries the flagged list holds
  uint touchedCount;     // nodes below the static watermark that a dynamic update changed
  uint touchedCapacity;  // entries the touched list holds
  uint levelStart[SVO_OCTREE_MAX_LEVELS];  // first tile of each level (level 1 = tile 0)
  uint levelEnd[SVO_OCTREE_MAX_LEVELS];    // one past the last tile of each level
};

SVO_NAMESPACE_END

#ifdef __cplusplus
static_assert(sizeof(svo::shared::OctreeBuildState) == 48 + 2 * 4 * SVO_OCTREE_MAX_LEVELS,
              "OctreeBuildState std430 size");
#endif

#endif
