// Reading the dense store back to the CPU, one texture level at a time (tests, the OpenVDB
// export), and the CPU reference of its filtered levels: the directional pre-integration of
// dense_mipmap.comp and the occupancy pyramid of dense_occupancy.comp, by the same
// definitions (shaders/shared/dense.h), for the tests to compare the GPU's levels with.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "dense/DenseStore.h"

namespace svo {

// One level of one texture: n^3 texels, x fastest, as floats (RGBA8 as value / 255).
struct DenseLevel {
  int n = 0;
  std::vector<glm::vec4> texels;
  [[nodiscard]] const glm::vec4& at(int x, int y, int z) const {
    return texels[(std::size_t(z) * std::size_t(n) + std::size_t(y)) * std::size_t(n) +
                  std::size_t(x)];
  }
  [[nodiscard]] glm::vec4& at(int x, int y, int z) {
    return texels[(std::size_t(z) * std::size_t(n) + std::size_t(y)) * std::size_t(n) +
                  std::size_t(x)];
  }
};

// Level `level` of a float or unorm texture of the store (radiance, albedo, normal, emission).
DenseLevel readDenseLevel(const gl::Texture& texture, int n, int level);
// Level `level` of an integer texture (occupancy, index), one value per texel.
std::vector<std::uint32_t> readDenseIntegers(const gl::Texture& texture, int n, int level);
// The packed positions of the store's occupied voxels, in slot order.
std::vector<std::uint32_t> readDenseVoxels(const DenseStore& store);

// Direction d (0..5: X+, X-, Y+, Y-, Z+, Z-) of one level from its children: along the axis,
// the two children of each row front to back in the direction of travel (c' = c1 + (1 - a1)
// c2, a' = a1 + (1 - a1) a2), the four rows averaged. In float, as the shader computes.
DenseLevel preIntegrate(const DenseLevel& children, int direction);

// The occupancy pyramid from level 0's occupied bits (0 or 1 per texel): levels 0..depth,
// bit 0 occupied, bit 1 near (occupied within one texel of the same level).
std::vector<std::vector<std::uint32_t>> occupancyPyramid(const std::vector<std::uint32_t>& level0,
                                                         int depth);

}  // namespace svo
