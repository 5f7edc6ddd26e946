// Octree build, prepare step: one thread writes the indirect dispatch arguments for the
// next pass from the counters on the GPU, so the level loop needs no CPU readback.
//   mode 0: before allocating: the next level's new tiles start at the tile counter;
//           dispatch one thread per newly flagged node.
//   mode 1: after allocating: close the range of the new tiles of level `level` + 1, empty
//           the flagged list, and dispatch one thread per node of the new tiles.
#include "lib/octree_build_common.glsl"
#include "shared/dispatch.h"

layout(local_size_x = 1) in;

uniform uint mode;  // SVO_PREPARE_* (shared/octree_build.h)

void main() {
  uint threads;
  if (mode == SVO_PREPARE_BEFORE_ALLOCATE) {
    state.levelStart[level + 1u] = min(state.tileCounter, state.tileCapacity);
    threads = min(state.flaggedCount, state.flaggedCapacity);
  } else {
    state.levelEnd[level + 1u] = min(state.tileCounter, state.tileCapacity);
    state.flaggedCount = 0u;
    threads = (state.levelEnd[level + 1u] - state.levelStart[level + 1u]) * 8u;
  }
  state.dispatchArgs = uvec4(svoDispatchGroups(threads), 0u);
}
