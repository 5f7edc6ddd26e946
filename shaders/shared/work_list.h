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

// The modes of shaders/work_list.comp (uniform `mode`), what each appends to the target list:
#define SVO_WORK_LIST_KEPT 0u     // the static nodes of the source list (last frame's list)
#define SVO_WORK_LIST_LEAVES 1u   // the leaf of each voxel fragment
#define SVO_WORK_LIST_READERS 2u  // the nodes whose mipmap reads a source node
#define SVO_WORK_LIST_RING 3u     // each source node and its 26 neighbours with bricks
#define SVO_WORK_LIST_CLEAR 4u    // no append: clears the marks of the target's own entries
#define SVO_WORK_LIST_PREPARE 5u  // no append: writes the target's indirect dispatch arguments

// The modes of shaders/dynamic_neighbours.comp (uniform `mode`), the candidate parents:
#define SVO_DYNAMIC_NEIGHBOURS_NEW_TILES 0u  // the nodes of the update's new tiles (a range)
#define SVO_DYNAMIC_NEIGHBOURS_TOUCHED 1u    // the static nodes the update changed (a list)
#define SVO_DYNAMIC_NEIGHBOURS_RESET 2u      // sets last update's listed pointers back to none

#ifdef __cplusplus
static_assert(sizeof(svo::shared::WorkListHeader) == 4 * SVO_WORK_LIST_HEADER_WORDS,
              "WorkListHeader std430 size");
#endif

#endif
