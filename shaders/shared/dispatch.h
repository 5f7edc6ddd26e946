// One-dimensional work over more threads than one dispatch dimension allows: the host splits
// the groups over x and y (svoDispatchGroups), and shaders read the linear thread index back
// with svoThreadIndex(). The group sizes are named here, for the shaders' layouts and the
// host's dispatches alike:
//   SVO_GROUP_SIZE  one-dimensional work (threads per group);
//   SVO_IMAGE_TILE  passes over an image, SVO_IMAGE_TILE^2 pixels per group;
//   SVO_VOLUME_TILE passes over a 3D texture, SVO_VOLUME_TILE^3 texels per group.
#ifndef SVO_DISPATCH_H
#define SVO_DISPATCH_H
#include "shared/common.h"

#define SVO_GROUP_SIZE 64u
#define SVO_IMAGE_TILE 8u
#define SVO_VOLUME_TILE 4u
#define SVO_MAX_GROUPS_X 65535u

SVO_NAMESPACE_BEGIN

// Groups for `threads` threads: x at most SVO_MAX_GROUPS_X, y as many rows as needed.
SVO_INLINE uvec3 svoDispatchGroups(uint threads) {
  uint groups = (threads + SVO_GROUP_SIZE - 1u) / SVO_GROUP_SIZE;
  uint x = min(groups, SVO_MAX_GROUPS_X);
  uint y = x == 0u ? 0u : (groups + x - 1u) / x;
  return uvec3(x, y, 1u);
}

// Groups covering n items with tiles of `tile`.
SVO_INLINE uint svoTiles(uint n, uint tile) { return (n + tile - 1u) / tile; }

SVO_NAMESPACE_END

#ifndef __cplusplus
uint svoThreadIndex() {
  return gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * gl_NumWorkGroups.x * SVO_GROUP_SIZE;
}
#endif

#endif
