// Octree build, prepare step: one thread writes the indirect dispatch arguments for the
// next pass from the counters on the GPU, so the level loop needs no CPU readback.
//   mode 0: before allocating level `level`: the next level's tiles start at the counter;
//           dispatch one thread per node of `level`.
//   mode 1: after allocating: close the range of level `level` + 1 and dispatch one thread
//           per node of its new tiles.
#include "lib/octree_build_common.glsl"

layout(local_size_x = 1) in;

uniform uint mode;

void main() {
  uint target = mode == 0u ? level : level + 1u;
  if (mode == 0u) {
    state.levelStart[level + 1u] = min(state.tileCounter, state.tileCapacity);
  } else {
    state.levelEnd[level + 1u] = min(state.tileCounter, state.tileCapacity);
  }
  uint nodeCount = (state.levelEnd[target] - state.levelStart[target]) * 8u;
  state.dispatchArgs = uvec4((nodeCount + SVO_OCTREE_GROUP - 1u) / SVO_OCTREE_GROUP, 1u, 1u, 0u);
}
