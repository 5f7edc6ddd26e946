// Brick allocation: one thread per node gives every non-empty node (subdivided, or a leaf
// holding fragments) a brick from the pool through an atomic counter, and stores the
// brick's grid coordinates in the node's brick word. Empty nodes keep no brick.
// A dynamic update runs it over its new tiles (firstNode on) and over the static nodes it
// changed (useTouched), with the counter starting at the static bricks' watermark.
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "shared/brick.h"
#include "shared/octree.h"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = SVO_BIND_NODE_POOL) restrict buffer NodePool { OctreeNode nodes[]; };
layout(std430, binding = SVO_BIND_BRICK_COUNTER) restrict buffer BrickCounter {
  uint brickCounter;
  uint brickOverflow;
};
layout(std430, binding = SVO_BIND_TOUCHED_NODES) readonly restrict buffer TouchedNodes {
  uint touched[];
};

uniform uint nodeCount;  // threads
uniform uint firstNode;  // the first node (range mode)
uniform uint useTouched;  // 1: thread i works on touched[i]
uniform uvec3 brickGrid;
// The kinds of node this dispatch gives bricks: SVO_NODE_SUBDIVIDE, SVO_NODE_LEAF or both. The
// static build gives the subdivided nodes theirs first, so that the leaves' bricks follow
// theirs in the pool (RadiancePool keeps the leaves' radiance in a texture of its own).
uniform uint kinds;

void main() {
  uint i = svoThreadIndex();
  if (i >= nodeCount) return;
  uint n = useTouched != 0u ? touched[i] : firstNode + i;
  if ((nodes[n].child & kinds) == 0u) return;
  uint b = atomicAdd(brickCounter, 1u);
  if (b >= brickGrid.x * brickGrid.y * brickGrid.z) {
    atomicExchange(brickOverflow, 1u);
    return;
  }
  nodes[n].brick = svoPackBrick(svoBrickCoord(b, brickGrid));
}
