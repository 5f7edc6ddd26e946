// The dense store's side of the cone tracer (lib/cone_trace.glsl, compiled with
// SVO_DENSE_STORE): the same functions the octree side defines, so that the tracer's step
// rule, opacity correction, compositing and skipping are the same code for both stores and
// only the sample lookup differs (docs/dense.md).
//  - coneSampleNode: a textureLod in the six radiance mip chains at level D - `level` (texel
//    size = the octree node size of that level) instead of a brick sample.
//  - coneLookup: no descent; one or two texel fetches in the occupancy pyramid say whether the
//    sample's cells of the two levels hold a voxel, and where the empty cell to skip ends.
#include "shared/bindings.h"
#include "shared/dense.h"

// The six radiance directions, SVO_TEX_CONE_*, by name (a sampler array may only be indexed
// uniformly); rgb premultiplied radiance, a the directional opacity. The occupancy pyramid
// on SVO_TEX_CONE_OCCUPANCY. (The octree's samplers, declared above these, are unused here.)
// Level 0 of the textures holds 2^coneDepth texels per axis.
layout(binding = SVO_TEX_CONE_XP) uniform sampler3D denseXp;
layout(binding = SVO_TEX_CONE_XN) uniform sampler3D denseXn;
layout(binding = SVO_TEX_CONE_YP) uniform sampler3D denseYp;
layout(binding = SVO_TEX_CONE_YN) uniform sampler3D denseYn;
layout(binding = SVO_TEX_CONE_ZP) uniform sampler3D denseZp;
layout(binding = SVO_TEX_CONE_ZN) uniform sampler3D denseZn;
layout(binding = SVO_TEX_CONE_OCCUPANCY) uniform usampler3D denseOccupancy;

// 0: the cells of a level without a voxel read 0, as the octree's empty nodes do (default);
// 1: the seed thesis's plain textureLod, whose trilinear filter also reads a texel's
// neighbours into empty cells (ConeSettings::densePlain, docs/dense.md).
uniform int conePlainDense;

// The octree's contract: nodeCoarse / nodeFine are SVO_NO_NEIGHBOUR where the cell of that
// level holds no voxel (then the sample reads 0), and the return value is the coarsest level
// at or above `coarse` whose cell is empty (0: none), for empty-space skipping. The plain
// variant never marks a cell empty and skips only where no voxel lies within one cell (the
// near bit), where every trilinear sample of that level and finer reads 0.
uint coneLookup(uvec3 p, uint coarse, uint fine, out uint nodeCoarse, out uint nodeFine) {
  nodeCoarse = 0u;
  nodeFine = 0u;
  uint bit = conePlainDense != 0 ? SVO_DENSE_NEAR : SVO_DENSE_OCCUPIED;
  uint empty = 0u;
  for (int l = int(coarse); l >= 1; --l) {
    uint lod = coneDepth - uint(l);
    if ((texelFetch(denseOccupancy, ivec3(p >> lod), int(lod)).r & bit) != 0u) break;
    empty = uint(l);
  }
  if (conePlainDense != 0) return empty;
  if (empty != 0u) {
    nodeCoarse = SVO_NO_NEIGHBOUR;
    nodeFine = SVO_NO_NEIGHBOUR;
  } else if (fine != coarse) {
    uint lod = coneDepth - fine;
    if ((texelFetch(denseOccupancy, ivec3(p >> lod), int(lod)).r & SVO_DENSE_OCCUPIED) == 0u)
      nodeFine = SVO_NO_NEIGHBOUR;
  }
  return empty;
}

vec4 coneSampleNode(uint node, uint level, vec3 u, vec3 dir) {
  if (node == SVO_NO_NEIGHBOUR) return vec4(0.0);
  float lod = float(coneDepth - level);
  vec3 w = dir * dir;
  vec4 x = dir.x < 0.0 ? textureLod(denseXn, u, lod) : textureLod(denseXp, u, lod);
  vec4 y = dir.y < 0.0 ? textureLod(denseYn, u, lod) : textureLod(denseYp, u, lod);
  vec4 z = dir.z < 0.0 ? textureLod(denseZn, u, lod) : textureLod(denseZp, u, lod);
  return vec4(w.x * x.rgb + w.y * y.rgb + w.z * z.rgb, w.x * x.a + w.y * y.a + w.z * z.a);
}
