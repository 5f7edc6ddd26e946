// Test kernel: every thread of a large one-dimensional dispatch marks its own slot.
#include "shared/bindings.h"
#include "shared/dispatch.h"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = SVO_BIND_TEST_MARKS) writeonly buffer Marks { uint marks[]; };

uniform uint threadCount;

void main() {
  uint i = svoThreadIndex();
  if (i < threadCount) marks[i] = i + 1u;
}
