// Test kernel: every thread of a large one-dimensional dispatch marks its own slot.
#include "shared/dispatch.h"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = 0) writeonly buffer Marks { uint marks[]; };

uniform uint threadCount;

void main() {
  uint i = svoThreadIndex();
  if (i < threadCount) marks[i] = i + 1u;
}
