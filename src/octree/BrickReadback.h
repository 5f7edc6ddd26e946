// Reading the brick pool back to the CPU: one texture at a time as floats, and the samples of
// one brick in it. For the tests that compare bricks with ReferenceBricks and for the export of
// the GPU octree (src/vdb/GpuOctreeExport.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "gl/Handles.h"

namespace svo {

// Level 0 of one brick texture, RGBA as floats (RGBA8 as value / 255, float formats exactly;
// R11F_G11F_B10F reads alpha 1).
class BrickTextureImage {
 public:
  BrickTextureImage() = default;
  BrickTextureImage(const gl::Texture& texture, glm::uvec3 texels);

  [[nodiscard]] glm::uvec3 texels() const { return texels_; }
  // Texel `at` (in texels; must lie inside).
  [[nodiscard]] glm::vec4 texel(glm::uvec3 at) const;
  // Sample t (0..26, x fastest) of the brick whose brick word is `brickWord`
  // (svoPackBrick of its brick coordinates).
  [[nodiscard]] glm::vec4 brickSample(std::uint32_t brickWord, int t) const;

 private:
  glm::uvec3 texels_{0};
  std::vector<float> rgba_;
};

// The sample at the brick's centre, (1, 1, 1).
inline constexpr int kBrickCentreSample = 13;

}  // namespace svo
