// The node a thread of a per-node pass works on. By default the pass runs over a level's
// tile range (uniforms levelStart, levelNodes); compiled with SVO_NODE_LIST it runs over a
// work list (SVO_BIND_WORK_LIST, shared/work_list.h) with an indirect dispatch instead.
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "shared/work_list.h"

#ifdef SVO_NODE_LIST
layout(std430, binding = SVO_BIND_WORK_LIST) readonly restrict buffer WorkList {
  WorkListHeader workHeader;
  uint workNodes[];
};

bool workNode(out uint node) {
  uint i = svoThreadIndex();
  node = 0u;
  if (i >= min(workHeader.count, workHeader.capacity)) return false;
  node = workNodes[i];
  return true;
}
#else
uniform uint levelStart;  // first tile of the level
uniform uint levelNodes;

bool workNode(out uint node) {
  uint i = svoThreadIndex();
  node = levelStart * 8u + i;
  return i < levelNodes;
}
#endif
