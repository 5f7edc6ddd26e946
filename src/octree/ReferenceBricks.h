// The CPU reference of the brick values: the leaf means of ReferenceOctree, the leaves' border
// transfer and the bottom-up mipmap over each node's whole lattice, by the same definitions
// as the GPU passes (docs/octree.md, shared/slab.h), rounded to the pool's formats after every
// step as the GPU stores them. Used by the tests and by the export tools.
#pragma once

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "octree/ReferenceOctree.h"

namespace svo {

using ReferenceBrick = std::array<glm::vec4, 27>;  // samples, x fastest

struct ReferenceBrickLevel {
  // Packed cell position at this level -> samples, for every node with a brick.
  std::unordered_map<std::uint32_t, ReferenceBrick> albedo;    // albedo * opacity, opacity
  std::unordered_map<std::uint32_t, ReferenceBrick> normal;    // (n * 0.5 + 0.5) * opacity, opacity
  std::unordered_map<std::uint32_t, ReferenceBrick> emission;  // radiance * opacity, opacity
  std::unordered_map<std::uint32_t, ReferenceBrick> opacity;   // directional x, y, z; isotropic
};

class ReferenceBricks {
 public:
  explicit ReferenceBricks(const ReferenceOctree& octree);

  // Final bricks of level 1..D (the leaves border-transferred, the others mipmapped).
  [[nodiscard]] const ReferenceBrickLevel& level(int l) const { return levels_[std::size_t(l)]; }
  [[nodiscard]] int depth() const { return int(levels_.size()) - 1; }

 private:
  std::vector<ReferenceBrickLevel> levels_;
};

}  // namespace svo
