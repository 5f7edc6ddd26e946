// Dynamic update, restore step: one thread per static node that the last dynamic update
// changed copies the node back from the static copy, so the dynamic part is rebuilt from the
// static watermark at a cost that follows the dynamic content, not the scene.
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "shared/octree.h"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = SVO_BIND_NODE_POOL) writeonly restrict buffer NodePool {
  OctreeNode nodes[];
};
layout(std430, binding = SVO_BIND_TOUCHED_NODES) readonly restrict buffer TouchedNodes {
  uint touched[];
};
layout(std430, binding = SVO_BIND_STATIC_NODES) readonly restrict buffer StaticNodes {
  OctreeNode staticNodes[];
};

uniform uint touchedCount;

void main() {
  uint i = svoThreadIndex();
  if (i >= touchedCount) return;
  uint node = touched[i];
  nodes[node] = staticNodes[node];
}
