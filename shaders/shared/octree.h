// The node pool of the sparse voxel octree (Crassin & Green 2012), shared by C++ and GLSL.
//
// Nodes are grouped in tiles of 2x2x2 siblings; node index = tile * 8 + child, with
// child = x | y << 1 | z << 2 from the bit of the node's position at its level. Tile 0 holds
// the eight children of the root (level 1); the root itself is implicit and always subdivided.
// The tree has L = D - 1 levels below the root for a grid of 2^D voxels per axis: as in
// Crassin et al. 2011, a leaf (level L) covers 2x2x2 voxels, which its brick holds at its
// corners (shared/brick.h). A node at level l (1..L) covers the cube of 2^(L - l) leaves,
// 2^(D - l) voxels, per axis at position (x, y, z) in units of that size.
//
// Each node is two words:
//   child: bits 0..29 the index of its child tile (0 = none: tile 0 is nobody's child),
//          bit 31 SVO_NODE_SUBDIVIDE (the node has children),
//          bit 30 SVO_NODE_LEAF (a leaf, level L, that holds voxel fragments).
//   brick: brick coordinates in the brick pool, 10:10:10 bits (filled by later passes).
#ifndef SVO_OCTREE_H
#define SVO_OCTREE_H
#include "shared/common.h"

#define SVO_NODE_SUBDIVIDE 0x80000000u
#define SVO_NODE_LEAF 0x40000000u
#define SVO_NODE_CHILD_MASK 0x3FFFFFFFu
#define SVO_NO_NEIGHBOUR 0xFFFFFFFFu
// A voxel position shifted right by this is its leaf's position (2x2x2 voxels per leaf).
#define SVO_LEAF_VOXEL_SHIFT 1u

// Neighbour pool: six node indices per node, in this order (SVO_NO_NEIGHBOUR where none).
#define SVO_NEIGHBOUR_XP 0u
#define SVO_NEIGHBOUR_XN 1u
#define SVO_NEIGHBOUR_YP 2u
#define SVO_NEIGHBOUR_YN 3u
#define SVO_NEIGHBOUR_ZP 4u
#define SVO_NEIGHBOUR_ZN 5u

SVO_NAMESPACE_BEGIN

struct OctreeNode {
  uint child;
  uint brick;
};

// Which of the eight children of a node at level `level` (0 = the root) holds leaf position p
// in a depth-D tree: bit (D - level - 1) of each coordinate.
SVO_INLINE uint svoChildIndex(uvec3 p, uint depth, uint level) {
  uint shift = depth - level - 1u;
  return ((p.x >> shift) & 1u) | (((p.y >> shift) & 1u) << 1u) | (((p.z >> shift) & 1u) << 2u);
}

SVO_NAMESPACE_END

#ifdef __cplusplus
static_assert(sizeof(svo::shared::OctreeNode) == 8, "OctreeNode is 8 bytes in std430");
#endif

#endif
