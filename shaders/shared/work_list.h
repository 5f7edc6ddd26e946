// A GPU work list of node indices: the dynamic update's per-level lists of the nodes whose
// values it recomputes. The header holds the count and the indirect dispatch arguments for a
// pass over the list (written by shaders/work_list.comp, mode prepare); the node indices
// follow it in the same buffer.
#ifndef SVO_WORK_LIST_H
#define SVO_WORK_LIST_H
#include "shared/common.h"

SVO_NAMESPACE_BEGIN

struct WorkListHeader {
  uvec4 dispatchArgs;  // xyz: groups for one thread per entry (svoDispatchGroups), w unused
  uint count;          // entries appended (may exceed capacity: then overflow is set)
  uint capacity;       // entries the buffer holds after the header
  uint overflow;       // 1 when an append found the list full
  uint pad;
};

SVO_NAMESPACE_END

#define SVO_WORK_LIST_HEADER_WORDS 8u

#ifdef __cplusplus
static_assert(sizeof(svo::shared::WorkListHeader) == 4 * SVO_WORK_LIST_HEADER_WORDS,
              "WorkListHeader std430 size");
#endif

#endif
