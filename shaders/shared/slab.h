// How directional opacity and radiance compose in the brick and radiance pools (docs/octree.md,
// "What a sample holds"). A sample of level l holds, per axis, the opacity of the slab one
// node of level l thick (2 lattice spacings) centred on it and crossed along that axis, and
// the opacity-premultiplied radiance a cone travelling through it receives. A leaf's value is
// its voxel's: the opacity of one voxel crossed, so the cone corrects a sample's opacity for
// its step as 1 - (1 - a)^(step / node size) (lib/cone_trace.glsl).
//
// Voxel fragments are opaque, so every opacity below 1 in the pools is a coverage: the
// fraction of the slab's cross-section that opaque voxels cover. Slabs that follow each
// other along an axis through one lattice point see the same cross-section, so their
// coverages overlap as far as they can (a wall along the axis covers the same part of both):
// the union of the two covers max(a, b), not 1 - (1 - a)(1 - b) as for independent
// absorbers, and the back slab shows only its part beyond the front's coverage. Two places
// compose slabs this way, the GPU passes and the CPU references alike:
//   - a leaf's sample on a face between two voxels: its slab is half in each voxel;
//   - a parent's sample, along each row of its children's lattice: its slab is exactly the
//     slabs of the two children's lattice points one step before and after it.
#ifndef SVO_SLAB_H
#define SVO_SLAB_H
#include "shared/common.h"

SVO_NAMESPACE_BEGIN

// Coverage of two slabs in a row, overlapping as far as they can.
SVO_INLINE float svoSlabOpacity(float front, float back) { return max(front, back); }

// Premultiplied radiance of the two, seen from the front: the front's own, and the back's
// for the part of its coverage that the front does not hide.
SVO_INLINE vec3 svoSlabRadiance(vec3 cFront, float aFront, vec3 cBack, float aBack) {
  return cFront + (aBack > aFront ? (aBack - aFront) / aBack : 0.0f) * cBack;
}

SVO_NAMESPACE_END

#endif
