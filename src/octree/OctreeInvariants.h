// What every pass that writes an Octree (src/octree/Octree.h) must leave true, checked after
// each of them: the build, the neighbour pass, the brick allocation and leaf write, and the
// dynamic update. Sizes and ranges only, on the CPU (no GPU read-back), so it runs in every
// build. The node contents are checked against the CPU reference by the tests.
#pragma once

#include "octree/Octree.h"

namespace svo {

// Throws std::logic_error naming `after` (the pass that just ran) and the first invariant
// that does not hold:
//   - the depth is 1..kMaxDepth; the pool holds at least one tile; tilesUsed <= tileCapacity;
//   - the node pool buffer holds tileCapacity tiles (it may have guard tiles after them);
//   - occupied, levelTiles, levelStart and levelRanges have one entry per level 0..depth;
//   - levelRanges[0] is empty; every range lies within the used tiles; no two ranges share a
//     tile; together they cover every used tile; each level's first range is the static
//     build's, (levelStart, levelTiles);
//   - node positions and neighbour pointers, where allocated, hold one word (positions) and
//     six words (neighbours) per node of the pool;
//   - the bricks handed out fit the brick grid; leaf accumulators, where allocated, hold
//     SVO_ACCUMULATOR_WORDS per brick of the grid.
void checkOctree(const Octree& octree, const char* after);

}  // namespace svo
