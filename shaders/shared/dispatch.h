// One-dimensional work over more threads than one dispatch dimension allows: the host splits
// the groups over x and y (svoDispatchGroups), and shaders read the linear thread index back
// with svoThreadIndex(). Group size 64 throughout.
#ifndef SVO_DISPATCH_H
#define SVO_DISPATCH_H
#include "shared/common.h"

#define SVO_GROUP_SIZE 64u
#define SVO_MAX_GROUPS_X 65535u

SVO_NAMESPACE_BEGIN

// Groups for `threads` threads: x at most SVO_MAX_GROUPS_X, y as many rows as needed.
SVO_INLINE uvec3 svoDispatchGroups(uint threads) {
  uint groups = (threads + SVO_GROUP_SIZE - 1u) / SVO_GROUP_SIZE;
  uint x = min(groups, SVO_MAX_GROUPS_X);
  uint y = x == 0u ? 0u : (groups + x - 1u) / x;
  return uvec3(x, y, 1u);
}

SVO_NAMESPACE_END

#ifndef __cplusplus
uint svoThreadIndex() {
  return gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * gl_NumWorkGroups.x * SVO_GROUP_SIZE;
}
#endif

#endif
