// Octree build, initialise step: one thread per node of the tiles just allocated clears it.
#include "shared/dispatch.h"
#include "lib/octree_build_common.glsl"

layout(local_size_x = SVO_GROUP_SIZE) in;

void main() {
  uint count = (state.levelEnd[level] - state.levelStart[level]) * 8u;
  uint i = svoThreadIndex();
  if (i >= count) return;
  uint node = state.levelStart[level] * 8u + i;
  nodes[node].child = 0u;
  nodes[node].brick = 0u;
}
