// The CPU reference octree: the topology the GPU top-down build (Crassin & Green 2012) must
// produce from a list of voxel fragments, and the exact mean of the fragments in each voxel.
// A grid of 2^D voxels per axis has its leaves at level L = D - 1, each holding 2x2x2 voxels
// (shared/octree.h); the voxels are the grid's level D.
// It sorts packed keys level by level instead of filling a dense grid, so depth 10 (1024^3
// leaves) fits in memory. See docs/octree-layout.md for the rules.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "shared/octree.h"
#include "shared/voxel_fragment.h"

namespace svo {

// One node of the tree (the implicit root excluded).
struct NodeRecord {
  std::uint8_t level = 0;      // 1..L
  std::uint32_t position = 0;  // packed like svoPackPosition, in cells of the level (2^(D-l))
  std::uint32_t flags = 0;     // SVO_NODE_SUBDIVIDE | SVO_NODE_LEAF bits only

  friend bool operator==(const NodeRecord&, const NodeRecord&) = default;
};

// Order by (level, position): the order of ReferenceOctree::nodes() and enumerateNodePool.
inline bool nodeRecordLess(const NodeRecord& a, const NodeRecord& b) {
  return a.level != b.level ? a.level < b.level : a.position < b.position;
}

class ReferenceOctree {
 public:
  static constexpr int kMinDepth = 4;
  static constexpr int kMaxDepth = 10;

  // The value of one voxel (level D, inside a leaf of level L) from its fragments, as the leaf
  // write computes it (shared/brick.h): each fragment weighted by its coverage of the voxel
  // (unpackUnorm4x8(albedo).a).
  struct VoxelValue {
    std::uint32_t position = 0;   // packed voxel position
    glm::vec3 albedo{0.0f};       // coverage-weighted mean of unpackUnorm4x8(albedo).rgb
    float opacity = 0.0f;         // the coverage summed, at most 1
    glm::vec3 normal{0.0f};       // coverage-weighted sum of the snorm8 normals, normalised;
                                  // zero when it cancels
    glm::vec3 emission{0.0f};     // radiance (not premultiplied): the emitters' radiance times
                                  // their coverage, over max(their coverage, 1), over opacity
    std::uint32_t fragments = 0;  // how many fragments fell in this voxel
  };

  // Throws std::invalid_argument for a depth outside [kMinDepth, kMaxDepth] or a fragment with
  // a coordinate >= 2^depth. `depth` is the voxels' depth D.
  ReferenceOctree(const std::vector<shared::VoxelFragment>& fragments, int depth);

  // The leaf level L = D - 1.
  [[nodiscard]] int depth() const { return depth_; }
  // The voxels' depth D.
  [[nodiscard]] int voxelDepth() const { return depth_ + int(SVO_LEAF_VOXEL_SHIFT); }
  // Voxels per axis: 2^D.
  [[nodiscard]] std::uint32_t resolution() const { return 1u << voxelDepth(); }

  // Every node of levels 1..L, sorted by (level, position). Level 1 always has its 8 nodes
  // (tile 0 exists even for an empty fragment list; the root is implicit).
  [[nodiscard]] const std::vector<NodeRecord>& nodes() const { return nodes_; }

  // Nodes at `level`: 1 for level 0 (the implicit root), 0 outside [0, L].
  [[nodiscard]] std::size_t nodeCount(int level) const;
  // Cells of `level` (0..D) that hold at least one fragment (level 0: 1 if any fragment):
  // the subdivided nodes for level < L, the leaves for level L, the occupied voxels for D.
  [[nodiscard]] std::size_t occupiedCount(int level) const;
  // Sorted packed positions of the occupied cells of `level` (0..D), empty outside.
  [[nodiscard]] const std::vector<std::uint32_t>& occupied(int level) const;

  // Tiles of 8 nodes in a pool holding exactly this tree: 1 + sum_{l=1}^{L-1} occupied(l).
  [[nodiscard]] std::size_t tileCount() const;
  // Element i: the tiles holding the nodes of level i + 1 (size L; element 0 is tile 0,
  // element i > 0 is occupied(i)). Sums to tileCount().
  [[nodiscard]] std::vector<std::size_t> tilesPerLevel() const;

  // One per occupied voxel, sorted by position.
  [[nodiscard]] const std::vector<VoxelValue>& voxels() const { return voxels_; }
  // The voxel at a packed position, or nullptr.
  [[nodiscard]] const VoxelValue* findVoxel(std::uint32_t position) const;

  [[nodiscard]] std::size_t fragmentCount() const { return fragmentCount_; }

 private:
  int depth_;  // L
  std::size_t fragmentCount_ = 0;
  std::vector<std::vector<std::uint32_t>> occupied_;  // [0..D]
  std::vector<std::size_t> nodeCounts_;               // [0..L]
  std::vector<NodeRecord> nodes_;
  std::vector<VoxelValue> voxels_;
};

}  // namespace svo
